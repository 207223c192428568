# Build-time generation of typed CAN codecs from a DBC file (hal/can/codegen/dbc_codegen, which
# uses the project's own DBC parser). Everything generated lands in the build tree; nothing
# generated is committed.
#
#   activedoor_dbc_codec(<name> DBC <file.dbc> NAME <name in messages> NAMESPACE <ns>
#                        STEM <include path without extension>)
#
# Targets it creates (static libraries, linking activedoor_can):
#   <name>          one struct per message, Pack/Unpack        #include "<STEM>.h"
#   <name>_testing  the same codecs, one double per signal     #include "<STEM>_testing.h"
#                   (tests only; EXCLUDE_FROM_ALL)
# Any edit of the DBC or of the generator reruns it; outputs whose content did not change keep
# their timestamp (Ninja restat), so only what really changed recompiles.

include_guard(GLOBAL)

function(activedoor_dbc_codec name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "DBC;NAME;NAMESPACE;STEM" "")
  if(NOT ARG_DBC OR NOT ARG_NAMESPACE OR NOT ARG_STEM)
    message(FATAL_ERROR "activedoor_dbc_codec(${name}): DBC, NAMESPACE and STEM are required")
  endif()
  get_filename_component(dbc "${ARG_DBC}" ABSOLUTE)
  if(NOT ARG_NAME)
    set(ARG_NAME "${dbc}")
  endif()
  set(gen "${CMAKE_CURRENT_BINARY_DIR}/gen")
  set(outputs "${gen}/${ARG_STEM}.h" "${gen}/${ARG_STEM}.cc"
              "${gen}/${ARG_STEM}_testing.h" "${gen}/${ARG_STEM}_testing.cc")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND dbc_codegen --dbc "${dbc}" --name "${ARG_NAME}" --namespace "${ARG_NAMESPACE}"
            --out-dir "${gen}" --stem "${ARG_STEM}"
    DEPENDS "${dbc}" dbc_codegen
    COMMENT "dbc_codegen: typed codecs of ${ARG_NAME}"
    VERBATIM)
  add_custom_target(${name}_generate DEPENDS ${outputs})

  add_library(${name} STATIC "${gen}/${ARG_STEM}.cc")
  add_dependencies(${name} ${name}_generate)
  target_include_directories(${name} SYSTEM PUBLIC "${gen}")
  target_link_libraries(${name} PUBLIC activedoor_can)
  activedoor_warnings(${name})  # unlike fastddsgen's output, ours compiles clean

  add_library(${name}_testing STATIC EXCLUDE_FROM_ALL "${gen}/${ARG_STEM}_testing.cc")
  add_dependencies(${name}_testing ${name}_generate)
  target_link_libraries(${name}_testing PUBLIC ${name})
  activedoor_warnings(${name}_testing)
endfunction()
