# Build-time generation of the message types from idl/*.idl. Everything generated lands in the
# build tree; nothing generated is committed.
#
#   activedoor_idl_libraries(<name> IDL_DIR <dir> FILES <a.idl> <b.idl> ...)
#
# FILES are relative to IDL_DIR (also the #include search path), listed dependencies first.
# Targets it creates (static libraries), with the include lines their users write:
#
#   <name>                   C++ types (fastddsgen) + Print/ToString/FromString + runtime topic types
#                              #include "activedoor/msg/<group>.h"       one interface group
#                              #include "activedoor/msg/types.h"         all groups
#                              #include "activedoor/msg/introspection.h" Print, TopicTypeOf<T>()
#                              #include "activedoor/msg/field_text.h"    SetField (text -> field)
#                            links fastcdr only (fastrtps headers, not the library: the lock-step
#                            simulation needs the types but no DDS).
#   <name>_fastdds           Fast DDS type support (fastddsgen XPubSubType) by DDS type name
#                              #include "activedoor/msg/fastdds_type_support.h"
#   <name>_cyclone           Cyclone DDS C types and topic descriptors (idlc)
#                              #include "activedoor/msg/cyclone/<group>.h"
#   <name>_testing           FillSample() for tests             (EXCLUDE_FROM_ALL)
#                              #include "activedoor/msg/testing.h"
#   <name>_cyclone_testing   EqualToCyclone() for interop tests (EXCLUDE_FROM_ALL)
#                              #include "activedoor/msg/cyclone_testing.h"
#
# Generated sources compile with warnings off (-w) and their include roots are SYSTEM, so the
# project's warning flags apply to our code only. Any edit of an IDL file or of the generator
# scripts reruns the generators (each step depends on all IDL files, since they include one
# another); outputs whose content did not change keep their timestamp, so with Ninja (restat)
# only what really changed recompiles.

include_guard(GLOBAL)

set(ACTIVEDOOR_IDL_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/idl_introspection.py")
set(ACTIVEDOOR_IDL_PARSER "${CMAKE_CURRENT_LIST_DIR}/idl_parser.py")
# The generated introspection implements activedoor/runtime/topic_type.h. That header is plain
# C++ (no middleware), so the message library takes its directory directly instead of linking
# the runtime, which itself links the messages.
get_filename_component(ACTIVEDOOR_RUNTIME_INCLUDE_DIR
                       "${CMAKE_CURRENT_LIST_DIR}/../components/runtime/include" ABSOLUTE)

if(NOT FASTDDSGEN)
  find_program(FASTDDSGEN fastddsgen REQUIRED)
endif()
find_program(ACTIVEDOOR_IDLC idlc REQUIRED)  # cyclonedds-tools; CycloneDDS exports no idlc target
if(NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()

function(activedoor_idl_libraries name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "IDL_DIR" "FILES")
  if(NOT ARG_IDL_DIR OR NOT ARG_FILES)
    message(FATAL_ERROR "activedoor_idl_libraries(${name}): IDL_DIR and FILES are required")
  endif()
  get_filename_component(idl_dir "${ARG_IDL_DIR}" ABSOLUTE)

  set(gen "${CMAKE_CURRENT_BINARY_DIR}/gen")
  set(prefix "activedoor/msg")
  set(fastdds_dir "${gen}/fastdds/${prefix}")           # fastddsgen + introspection output
  set(cyclone_dir "${gen}/cyclone/${prefix}/cyclone")   # idlc output
  set(interop_dir "${gen}/interop/${prefix}")           # cyclone_testing.*

  set(idl_paths "")
  set(types_sources "")
  set(pubsub_sources "")
  set(cyclone_sources "")
  set(generated_headers "")
  foreach(file IN LISTS ARG_FILES)
    set(path "${idl_dir}/${file}")
    if(NOT EXISTS "${path}")
      message(FATAL_ERROR "activedoor_idl_libraries(${name}): ${path} does not exist")
    endif()
    list(APPEND idl_paths "${path}")
    get_filename_component(stem "${file}" NAME_WE)
    list(APPEND types_sources "${fastdds_dir}/${stem}.cxx")
    list(APPEND pubsub_sources "${fastdds_dir}/${stem}PubSubTypes.cxx")
    list(APPEND generated_headers "${fastdds_dir}/${stem}.h" "${fastdds_dir}/${stem}PubSubTypes.h")
    list(APPEND cyclone_sources "${cyclone_dir}/${stem}.c")
  endforeach()
  set(scripts "${ACTIVEDOOR_IDL_SCRIPT}" "${ACTIVEDOOR_IDL_PARSER}")

  # The script runs fastddsgen quietly and patches its output in the same step (fastddsgen 2.3
  # gets nested keys wrong, see fix-keys), so a half-patched state is never compiled.
  add_custom_command(
    OUTPUT ${types_sources} ${pubsub_sources} ${generated_headers}
    COMMAND "${Python3_EXECUTABLE}" "${ACTIVEDOOR_IDL_SCRIPT}" fastddsgen
            --fastddsgen "${FASTDDSGEN}" --fastdds-dir "${fastdds_dir}" -I "${idl_dir}" ${idl_paths}
    DEPENDS ${idl_paths} ${scripts}
    COMMENT "fastddsgen: C++ types of ${name}"
    VERBATIM)

  set(glue_outputs
      "${fastdds_dir}/types.h"
      "${fastdds_dir}/introspection.h" "${fastdds_dir}/introspection.cc"
      "${fastdds_dir}/field_text.h" "${fastdds_dir}/field_text.cc"
      "${fastdds_dir}/fastdds_type_support.h" "${fastdds_dir}/fastdds_type_support.cc"
      "${fastdds_dir}/testing.h" "${fastdds_dir}/testing.cc"
      "${interop_dir}/cyclone_testing.h" "${interop_dir}/cyclone_testing.cc")
  add_custom_command(
    OUTPUT ${glue_outputs}
    COMMAND "${Python3_EXECUTABLE}" "${ACTIVEDOOR_IDL_SCRIPT}" generate
            --out-dir "${gen}/fastdds" --cyclone-out-dir "${gen}/interop"
            --prefix "${prefix}" --cyclone-prefix "${prefix}/cyclone"
            -I "${idl_dir}" ${idl_paths}
    DEPENDS ${idl_paths} ${scripts}
    COMMENT "idl_introspection.py: Print, topic types, type support, test helpers of ${name}"
    VERBATIM)

  list(TRANSFORM cyclone_sources REPLACE "\\.c$" ".h" OUTPUT_VARIABLE cyclone_headers)
  add_custom_command(
    OUTPUT ${cyclone_sources} ${cyclone_headers}
    COMMAND "${Python3_EXECUTABLE}" "${ACTIVEDOOR_IDL_SCRIPT}" idlc
            --idlc "${ACTIVEDOOR_IDLC}" --out-dir "${gen}/cyclone" --cyclone-prefix "${prefix}/cyclone"
            -I "${idl_dir}" ${idl_paths}
    DEPENDS ${idl_paths} ${scripts}
    COMMENT "idlc: Cyclone DDS C types of ${name}"
    VERBATIM)

  # One target owns the generation steps, so that the Makefile generators never run a step
  # twice in parallel for two libraries that share its outputs.
  add_custom_target(${name}_generate DEPENDS
      ${types_sources} ${pubsub_sources} ${generated_headers} ${glue_outputs}
      ${cyclone_sources} ${cyclone_headers})

  # C++ types, Print, runtime topic types.
  add_library(${name} STATIC ${types_sources} "${fastdds_dir}/introspection.cc"
                             "${fastdds_dir}/field_text.cc"
                             "${fastdds_dir}/types.h" "${fastdds_dir}/introspection.h"
                             "${fastdds_dir}/field_text.h")
  target_include_directories(${name} SYSTEM PUBLIC
      "${gen}/fastdds" "${ACTIVEDOOR_RUNTIME_INCLUDE_DIR}"
      # fixed_size_string.hpp of the bounded strings is header-only.
      $<TARGET_PROPERTY:fastrtps,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(${name} PUBLIC fastcdr)

  add_library(${name}_fastdds STATIC ${pubsub_sources} "${fastdds_dir}/fastdds_type_support.cc")
  target_link_libraries(${name}_fastdds PUBLIC ${name} fastrtps)

  add_library(${name}_cyclone STATIC ${cyclone_sources})
  target_include_directories(${name}_cyclone SYSTEM PUBLIC "${gen}/cyclone")
  target_link_libraries(${name}_cyclone PUBLIC CycloneDDS::ddsc)

  add_library(${name}_testing STATIC EXCLUDE_FROM_ALL "${fastdds_dir}/testing.cc")
  target_link_libraries(${name}_testing PUBLIC ${name})

  add_library(${name}_cyclone_testing STATIC EXCLUDE_FROM_ALL "${interop_dir}/cyclone_testing.cc")
  target_include_directories(${name}_cyclone_testing SYSTEM PUBLIC "${gen}/interop")
  target_link_libraries(${name}_cyclone_testing PUBLIC ${name} ${name}_cyclone)

  foreach(target ${name} ${name}_fastdds ${name}_cyclone ${name}_testing ${name}_cyclone_testing)
    add_dependencies(${target} ${name}_generate)
    target_compile_options(${target} PRIVATE -w)
    target_compile_features(${target} PUBLIC cxx_std_20)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endforeach()
endfunction()
