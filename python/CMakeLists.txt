# The Python package `specula` (this folder's specula/) with its extension specula._core, laid out
# in the build tree as <build>/python/specula/ so that PYTHONPATH=<build>/python imports it, and
# installed into SPECULA_PYTHON_INSTALL_DIR (relative to the install prefix). The extension links
# the static library, so it needs no libspecula.so beside it.
pybind11_add_module(specula_python_core MODULE NO_EXTRAS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/scene_binding.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/render_binding.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cosn_binding.cpp)
set(SPECULA_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/specula)
set_target_properties(specula_python_core PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${SPECULA_PYTHON_BUILD_DIR})
target_link_libraries(specula_python_core PRIVATE specula::specula_static)
# Only PyInit__core is exported: the static library's public symbols stay inside the module, so
# it cannot clash with a libspecula.so that the same process loads.
target_link_options(specula_python_core PRIVATE -Wl,--exclude-libs,ALL)
target_compile_options(specula_python_core PRIVATE -Wall -Wextra)

# The package's Python files, copied beside the extension (configure_file re-runs CMake when one
# changes, so the build tree always has the sources' version).
file(GLOB_RECURSE SPECULA_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/specula
     ${CMAKE_CURRENT_SOURCE_DIR}/specula/*.py)
foreach(file ${SPECULA_PYTHON_FILES})
  configure_file(specula/${file} ${SPECULA_PYTHON_BUILD_DIR}/${file} COPYONLY)
endforeach()

# Debian's interpreter puts /usr/local/lib/python3.X/dist-packages on sys.path (its sysconfig
# scheme is posix_local); other interpreters use lib/python3.X/site-packages under their prefix.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_default_scheme())"
                OUTPUT_VARIABLE _specula_python_scheme OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_specula_python_scheme STREQUAL "posix_local")
  set(_specula_python_packages dist-packages)
else()
  set(_specula_python_packages site-packages)
endif()
set(SPECULA_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_specula_python_packages}"
    CACHE STRING "Where cmake --install puts the Python package `specula`, relative to the prefix")
if(SPECULA_INSTALL)
  install(TARGETS specula_python_core LIBRARY DESTINATION ${SPECULA_PYTHON_INSTALL_DIR}/specula)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/specula/ DESTINATION ${SPECULA_PYTHON_INSTALL_DIR}/specula
          FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
endif()

# pytest over python/tests against the build tree, from the project root (where no `specula`
# folder shadows the built package) (Release only: an extension built with ASan
# would need the sanitizer runtime preloaded into python3). pytest exits 5 when it collected no
# test, which must fail, not pass: ctest fails on any exit status but 0.
if(SPECULA_BUILD_TESTS AND NOT SPECULA_SANITIZE)
  add_test(NAME PythonModuleTests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider python/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(PythonModuleTests PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;SPECULA_CLI=$<$<TARGET_EXISTS:specula_cli>:$<TARGET_FILE:specula_cli>>;SPECULA_MODELS_DIR=${SPECULA_MODELS_DIR}")
endif()
