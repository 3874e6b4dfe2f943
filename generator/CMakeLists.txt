# The kinsynth tool, one static library per stage:
# parse -> model -> kinematics (numeric) -> symbolic (GiNaC) -> analysis ->
# synthesis -> codegen; estimation (axis identification, least squares,
# experiment design) on the numeric model; the file formats (io/) and the
# reports (report/) on top of the stages, which never include them; and the
# command-line front end in cli/.
# The runtime's header-only solver, covariance and rank rule (the target
# kinsynth::runtime, defined before this directory) serve the tool too: one
# of each.
add_subdirectory(error)
add_subdirectory(model)
add_subdirectory(parse)
add_subdirectory(kinematics)
add_subdirectory(symbolic)
add_subdirectory(analysis)
add_subdirectory(synthesis)
add_subdirectory(estimation)
add_subdirectory(codegen)
add_subdirectory(io)
add_subdirectory(report)
add_subdirectory(cli)
