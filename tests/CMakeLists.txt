find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Every test runs once per lane set (docs/design.md "Lane dispatch"): each tests/test_*.cpp is
# built per set against specula_internal_<set> (the set's lane code called directly, compiled
# with its flags), and ctest runs it with SPECULA_LANES=<set>, so the public API and the command
# line it calls take the same path. The first set's executables keep the plain names
# (test_lanes); the others get the set as suffix (test_lanes_portable) and as ctest prefix
# (portable.Lanes.*). Every test also carries its set as a label.
# Test-only code shared by several tests (the oracle rasterizer, the double reference renderer).
file(GLOB SPECULA_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
foreach(set ${SPECULA_LANE_SETS})
  if(set STREQUAL SPECULA_FIRST_LANE_SET)
    set(SPECULA_TEST_SUFFIX_${set} "")
    set(SPECULA_TEST_PREFIX_${set} "")
  else()
    set(SPECULA_TEST_SUFFIX_${set} _${set})
    set(SPECULA_TEST_PREFIX_${set} ${set}.)
  endif()
  add_library(specula_test_support${SPECULA_TEST_SUFFIX_${set}} STATIC ${SPECULA_TEST_SUPPORT})
  target_link_libraries(specula_test_support${SPECULA_TEST_SUFFIX_${set}} PUBLIC
                        specula_internal_${set} specula_lane_sets_built GTest::gtest)
  target_include_directories(specula_test_support${SPECULA_TEST_SUFFIX_${set}} PUBLIC
                             ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(specula_test_support${SPECULA_TEST_SUFFIX_${set}} PUBLIC
    SPECULA_MODELS_DIR="${SPECULA_MODELS_DIR}"
    $<$<TARGET_EXISTS:specula_cli>:SPECULA_CLI_PATH="$<TARGET_FILE:specula_cli>">)
endforeach()

# ctest labels, chosen per test executable, for `ctest -L` / `-LE`: each test is `fast` or `slow`
# (one of its cases takes more than about 5 s in Release on the 2-core build VM), plus `threads`
# when it runs several threads and `models` when it reads the shared sample models.
set(SPECULA_SLOW_TESTS test_cosn_accuracy test_cosn_cli test_cosn_contract test_cosn_fit_script
                       test_cosn_report_cli test_profile_cli test_render_cli)
set(SPECULA_THREADS_TESTS test_gltf_render test_public_renderer test_render_cli test_thread_determinism)
set(SPECULA_MODELS_TESTS test_cosn_auto test_gltf_cli test_gltf_models test_gltf_render
                         test_mesh_tangents test_render_models)
# Reliability (docs/reliability.md): the tests that start the command line for every injected
# write fault, the extreme scenes (a 16384 x 16384 image, 10 million triangles) and the long run
# of 10,000 frames; tests/allocation_counter.h replaces operator new in the tests that include it.
list(APPEND SPECULA_SLOW_TESTS test_output_faults test_extreme_scenes test_long_run)
list(APPEND SPECULA_THREADS_TESTS test_extreme_scenes test_long_run)
list(APPEND SPECULA_MODELS_TESTS test_gltf_validation)

# One executable per tests/test_*.cpp and lane set, each test case registered with ctest.
file(GLOB SPECULA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${SPECULA_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name IN_LIST SPECULA_SLOW_TESTS)
    set(name_labels slow)
  else()
    set(name_labels fast)
  endif()
  if(name IN_LIST SPECULA_THREADS_TESTS)
    list(APPEND name_labels threads)
  endif()
  if(name IN_LIST SPECULA_MODELS_TESTS)
    list(APPEND name_labels models)
  endif()
  foreach(set ${SPECULA_LANE_SETS})
    set(target ${name}${SPECULA_TEST_SUFFIX_${set}})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE specula_test_support${SPECULA_TEST_SUFFIX_${set}}
                                            GTest::gtest_main)
    set(labels ${name_labels} ${set})
    # The labels are set by a script ctest runs after the discovered tests' own, on the list
    # discovery leaves in ${target}_TESTS: gtest_discover_tests's PROPERTIES would split a list.
    gtest_discover_tests(${target} TEST_PREFIX "${SPECULA_TEST_PREFIX_${set}}"
                         DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 ENVIRONMENT SPECULA_LANES=${set})
    set(labels_script ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
    file(WRITE ${labels_script}
         "if(${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_script})
  endforeach()
endforeach()

# Reads the shared models' TANGENT attributes itself, through tinygltf.
foreach(set ${SPECULA_LANE_SETS})
  target_link_libraries(test_mesh_tangents${SPECULA_TEST_SUFFIX_${set}} PRIVATE TinyGLTF::TinyGLTF)
endforeach()
# An unknown SPECULA_LANES value is an error value from the library (tests/test_lane_path.cpp).
add_test(NAME LanePathForcedToAnUnknownValue
         COMMAND test_lane_path --gtest_filter=LanePath.UnknownForcedPathIsAnErrorValueEverywhere)
set_tests_properties(LanePathForcedToAnUnknownValue PROPERTIES
                     ENVIRONMENT SPECULA_LANES=sse9 LABELS fast)

# Comments state contracts and reasons, never history (scripts/check_comments.py), and the
# checker's own samples of what must and must not be reported.
add_test(NAME CommentsStateContracts
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_comments.py)
add_test(NAME CommentsCheckerSelfTest
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_comments.py --self-test)
set_tests_properties(CommentsStateContracts CommentsCheckerSelfTest PROPERTIES LABELS fast)

# The committed cos^n accuracy table (`specula cosn accuracy --csv`), checked by
# test_cosn_accuracy; the README's table must be what scripts/cosn_tables.py writes from it.
set(SPECULA_COSN_ACCURACY_CSV ${PROJECT_SOURCE_DIR}/docs/data/cosn_accuracy.csv)
foreach(set ${SPECULA_LANE_SETS})
  target_compile_definitions(test_cosn_accuracy${SPECULA_TEST_SUFFIX_${set}} PRIVATE
    SPECULA_COSN_ACCURACY_CSV="${SPECULA_COSN_ACCURACY_CSV}")
endforeach()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME CosnTables.ReadmeTableIsGeneratedFromTheCommittedCsv
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cosn_tables.py --check
                   --csv ${SPECULA_COSN_ACCURACY_CSV} --readme ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(CosnTables.ReadmeTableIsGeneratedFromTheCommittedCsv PROPERTIES LABELS fast)
endif()

# The public cos^n test compiled once more with only include/ (and GoogleTest) on the include
# path: <specula/cosn.h> builds without any internal header.
add_library(public_cosn_header_alone OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/test_public_cosn.cpp)
target_include_directories(public_cosn_header_alone PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(public_cosn_header_alone PRIVATE GTest::gtest)
target_compile_options(public_cosn_header_alone PRIVATE -Wall -Wextra)

# The shared library exports exactly the public API listed in cmake/abi_symbols.txt.
add_test(NAME ExportedSymbolsMatchTheCommittedList
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_exports.py
                 $<TARGET_FILE:specula_shared> ${PROJECT_SOURCE_DIR}/cmake/abi_symbols.txt)

# The installed package used as an embedder would (scripts/test_installed_package.py): examples/
# built against it (shared and static), the README's example compiled with pkg-config's flags.
# Not in a sanitizer build: its library needs the sanitizer runtime, which an embedder's build
# does not link.
if(TARGET specula_cli AND NOT SPECULA_SANITIZE)
  add_test(NAME InstalledPackageBuildsTheExamplesAndTheReadmeExample
           COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/test_installed_package.py
                   ${PROJECT_BINARY_DIR} $<TARGET_FILE:specula_cli>)
endif()

# report.html in headless Chromium (tests/test_report_browser.cpp): where the screenshot of the
# page it checks is written, for a person to look at.
foreach(set ${SPECULA_LANE_SETS})
  target_compile_definitions(test_report_browser${SPECULA_TEST_SUFFIX_${set}} PRIVATE
    SPECULA_REPORT_SCREENSHOT="${CMAKE_CURRENT_BINARY_DIR}/report-browser-screenshot${SPECULA_TEST_SUFFIX_${set}}.png")
endforeach()
