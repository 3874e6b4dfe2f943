# kinsynth_add_model(<target> MODEL <file.kin|.urdf|.yaml>
#                    MEASURE position|pose|relative-position|relative-pose
#                    [METHOD rules|columns] [STRATEGY <strategy> | AS_WRITTEN]
#                    [TOOL_POINT <x,y,z>] [SEED <n>] [NAME <name>])
#
# Generates the specialised C++ of a kinematic model at build time and makes
# it available as the INTERFACE library <target>, whose include directory
# holds <name>.hpp (namespace kinsynth::generated::<name>); it links
# kinsynth::generated_support, the header that all generated code includes.
#
# By default the code is that of the model `kinsynth generate` synthesises
# for the measurement (complete and irreducible); STRATEGY chooses the
# column-selection strategy of that synthesis, AS_WRITTEN skips it and keeps
# the model file's own non-fixed parameters. METHOD chooses the synthesis
# method (rules by default, which give way to columns where they do not
# apply), TOOL_POINT the measured point in the end frame (metres, "x,y,z";
# required for a position rig when the model has none, e.g. a URDF), SEED the
# seed of the sampled configurations. With relative-position or
# relative-pose (a measuring system at an unknown place) the code also
# carries the measuring frame's placement, its six parameters last.
#
# The generated header needs C++17; <target> requires cxx_std_17 of its
# consumers (the runtime library, which uses concepts, needs C++20).
#
# The code is regenerated whenever the model file or the kinsynth executable
# (which carries its templates) changes, so a build never uses stale code.
#
# The generator is the executable target kinsynth::kinsynth: the imported one
# of an installed package (find_package(kinsynth)), or the alias of the
# in-tree target inside kinsynth's own build.
include_guard(GLOBAL)

function(kinsynth_add_model target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "AS_WRITTEN" "MODEL;MEASURE;METHOD;STRATEGY;TOOL_POINT;SEED;NAME" "")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "kinsynth_add_model(${target}): unexpected arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(arg_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "kinsynth_add_model(${target}): no value given for ${arg_KEYWORDS_MISSING_VALUES}")
  endif()
  if(NOT arg_MODEL)
    message(FATAL_ERROR "kinsynth_add_model(${target}): MODEL <file.kin> is required")
  endif()
  if(NOT arg_MEASURE)
    message(FATAL_ERROR "kinsynth_add_model(${target}): MEASURE position|pose|relative-position|relative-pose is required")
  endif()
  if(NOT arg_MEASURE MATCHES "^(position|pose|relative-position|relative-pose)$")
    message(FATAL_ERROR "kinsynth_add_model(${target}): MEASURE must be position, pose, relative-position or "
                        "relative-pose, got '${arg_MEASURE}'")
  endif()
  if(arg_AS_WRITTEN AND (arg_STRATEGY OR arg_METHOD))
    message(FATAL_ERROR "kinsynth_add_model(${target}): METHOD and STRATEGY choose how the model is synthesised; "
                        "they do not go with AS_WRITTEN")
  endif()
  if(arg_METHOD AND NOT arg_METHOD MATCHES "^(rules|columns)$")
    message(FATAL_ERROR "kinsynth_add_model(${target}): METHOD must be rules or columns, got '${arg_METHOD}'")
  endif()
  if(arg_TOOL_POINT AND NOT arg_TOOL_POINT MATCHES "^[^,]+,[^,]+,[^,]+$")
    message(FATAL_ERROR "kinsynth_add_model(${target}): TOOL_POINT must be x,y,z (metres, or with units such as "
                        "10mm), got '${arg_TOOL_POINT}'")
  endif()
  if(DEFINED arg_SEED AND NOT arg_SEED MATCHES "^[0-9]+$")
    message(FATAL_ERROR "kinsynth_add_model(${target}): SEED must be a non-negative integer, got '${arg_SEED}'")
  endif()
  if(NOT TARGET kinsynth::kinsynth)
    message(FATAL_ERROR "kinsynth_add_model(${target}): no kinsynth::kinsynth executable; "
                        "call find_package(kinsynth) first")
  endif()
  if(NOT TARGET kinsynth::generated_support)
    message(FATAL_ERROR "kinsynth_add_model(${target}): no kinsynth::generated_support target; "
                        "call find_package(kinsynth) first")
  endif()

  get_filename_component(model_file "${arg_MODEL}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  # A model may itself be built (e.g. by `kinsynth synthesize` in a custom
  # command of this directory); only a missing source file is an error.
  get_source_file_property(model_is_generated "${model_file}" GENERATED)
  if(NOT EXISTS "${model_file}" AND NOT model_is_generated)
    message(FATAL_ERROR "kinsynth_add_model(${target}): model file '${model_file}' does not exist")
  endif()

  # The name becomes a C++ namespace and a file name, so it must be an identifier.
  if(arg_NAME)
    set(name "${arg_NAME}")
    set(name_origin "NAME")
    set(name_hint "")
  else()
    get_filename_component(name "${model_file}" NAME_WE)
    set(name_origin "the model file's stem")
    set(name_hint "; give NAME")
  endif()
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "kinsynth_add_model(${target}): ${name_origin} '${name}' is not a C++ identifier${name_hint}")
  endif()

  set(synthesis_options "")
  if(arg_METHOD)
    list(APPEND synthesis_options --method "${arg_METHOD}")
  endif()
  if(arg_STRATEGY)
    list(APPEND synthesis_options --strategy "${arg_STRATEGY}")
  elseif(arg_AS_WRITTEN)
    list(APPEND synthesis_options --as-written)
  endif()
  if(arg_TOOL_POINT)
    list(APPEND synthesis_options --tool-point "${arg_TOOL_POINT}")
  endif()
  if(DEFINED arg_SEED)
    list(APPEND synthesis_options --seed "${arg_SEED}")
  endif()

  # One directory per target, so that two targets may share a NAME.
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/kinsynth_models/${target}")
  set(header "${out_dir}/${name}.hpp")

  add_custom_command(
    OUTPUT "${header}"
    COMMAND kinsynth::kinsynth generate "${model_file}" --measure "${arg_MEASURE}" ${synthesis_options}
            --name "${name}" --out "${out_dir}"
    # The generator compiles its templates in, so depending on the executable
    # also covers a change of template.
    DEPENDS "${model_file}" kinsynth::kinsynth
    COMMENT "kinsynth: generating ${name}.hpp (${arg_MEASURE}) from ${model_file}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS "${header}")

  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE "${out_dir}")
  # The header includes kinsynth/generated_support.hpp.
  target_link_libraries(${target} INTERFACE kinsynth::generated_support)
  target_compile_features(${target} INTERFACE cxx_std_17)
  # Followed transitively by everything that links ${target} (CMake >= 3.19).
  add_dependencies(${target} ${target}_generate)
endfunction()
