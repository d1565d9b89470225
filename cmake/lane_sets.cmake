# Lane sets (docs/design.md "Lane dispatch"): the per-sample code compiled once per lane
# implementation and partially linked into one object per set, whose only global symbols are the
# set's entry points. Inline functions, template instantiations (ours, GLM's, the standard
# library's), vtables and static data of a set become local symbols of its object, so the final
# link can never resolve a baseline reference to an AVX2 copy. The set's dynamic initialisers
# are moved out of .init_array into a section `specula_init_<set>` that the dispatcher runs once
# it has chosen the set (dispatch/lane_choice.cpp), so no AVX2 code runs before the CPU is checked.

# Partially links `objects` (a list, may hold generator expressions) into `output` and keeps
# global only the symbols in `keep` (plain names or wildcards).
function(specula_partial_link output set objects keep depends)
  set(keep_args "")
  foreach(symbol ${keep})
    list(APPEND keep_args "--keep-global-symbol=${symbol}")
  endforeach()
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_LINKER} -r --force-group-allocation -o ${output}.whole ${objects}
    COMMAND ${CMAKE_OBJCOPY} --wildcard ${keep_args}
            --rename-section .init_array=specula_init_${set} ${output}.whole ${output}
    DEPENDS ${depends} ${objects}
    COMMAND_EXPAND_LISTS
    COMMENT "Partially linking lane set ${set}: ${output}"
    VERBATIM)
  set_source_files_properties(${output} PROPERTIES EXTERNAL_OBJECT ON GENERATED ON)
endfunction()

# An executable whose `sources` (with their own main) run per lane set: they are compiled once
# per set (main renamed specula_main_<set>), partially linked with that set's lane objects, and
# a baseline main (dispatch/dispatch_main.cpp) calls the chosen set's. `libraries` are linked
# to every part (usage requirements: include folders, definitions). The set's flags come from
# specula_set_flags_<set> (CMakeLists.txt).
function(specula_add_dispatched_executable name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "OUTPUT_NAME" "SOURCES;LIBRARIES")
  set(parts "")
  foreach(set ${SPECULA_LANE_SETS})
    add_library(${name}_${set} OBJECT ${arg_SOURCES})
    target_link_libraries(${name}_${set} PRIVATE specula_lane_set_${set}_raw ${arg_LIBRARIES})
    target_compile_definitions(${name}_${set} PRIVATE main=specula_main_${set})
    set(part ${CMAKE_CURRENT_BINARY_DIR}/${name}_${set}.o)
    specula_partial_link(${part} ${set}
      "$<TARGET_OBJECTS:${name}_${set}>;$<TARGET_OBJECTS:specula_lanes_${set}>"
      "specula_lane_set_${set};*specula_main_${set}*" "${name}_${set};specula_lanes_${set}")
    list(APPEND parts ${part})
    set_property(GLOBAL APPEND PROPERTY SPECULA_LANE_SET_PARTS ${part})
  endforeach()
  if(NOT TARGET specula_dispatch_main)
    add_library(specula_dispatch_main OBJECT ${PROJECT_SOURCE_DIR}/dispatch/dispatch_main.cpp)
    target_link_libraries(specula_dispatch_main PRIVATE specula_glue_usage)
  endif()
  add_executable(${name} $<TARGET_OBJECTS:specula_dispatch_main> $<TARGET_OBJECTS:specula_glue>
                         ${parts})
  target_link_libraries(${name} PRIVATE specula_glue_usage ${arg_LIBRARIES})
  if(arg_OUTPUT_NAME)
    set_target_properties(${name} PROPERTIES OUTPUT_NAME ${arg_OUTPUT_NAME})
  endif()
endfunction()
