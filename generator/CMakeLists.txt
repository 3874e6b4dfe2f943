# The kinsynth tool, one static library per stage:
# parse -> model -> kinematics (numeric) -> symbolic (GiNaC) -> analysis ->
# synthesis -> codegen; estimation (axis identification, least squares,
# experiment design) on the numeric model; and the command-line front end in cli/.
add_subdirectory(model)
add_subdirectory(parse)
add_subdirectory(kinematics)
add_subdirectory(symbolic)
add_subdirectory(analysis)
add_subdirectory(synthesis)
add_subdirectory(estimation)
add_subdirectory(urdf)
add_subdirectory(codegen)
add_subdirectory(cli)
