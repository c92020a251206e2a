# Tests: GoogleTest unit tests of the pure physics functions, and the verification and
# regression decks run through lmp_auto by pytest (Debian's python3-pytest).
find_package(GTest REQUIRED)
# The pure sources (no LIGGGHTS): kernels (*_kernel.cpp), the argument parser and the bond store
# of fix bond/parallel, the Lanczos iteration. Each has its test, tests/unit/test_<source>.cpp.
set(FLEXNET_PURE_SOURCES fix_wirenet_kernel fix_wirenet_args check_vars_kernel bond_parallel_kernel bond_parallel_substep_kernel
    rolling_model_cdt_own_kernel pair_gran_contact_loop_kernel fix_bond_parallel_args fix_bond_parallel_store
    lanczos fix_bond_parallel_contacts)
set(FLEXNET_UNIT_SOURCES "")
foreach(name ${FLEXNET_PURE_SOURCES})
  list(APPEND FLEXNET_UNIT_SOURCES unit/test_${name}.cpp "${CMAKE_SOURCE_DIR}/src_plugin/${name}.cpp")
endforeach()
add_executable(flexnet_unit_tests ${FLEXNET_UNIT_SOURCES})
set_source_files_properties(${FLEXNET_SELECT_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-trapping-math)  # as lmp_auto
target_compile_options(flexnet_unit_tests PRIVATE -fno-math-errno -ffp-contract=off -Wall -Wextra)  # as lmp_auto
if(FLEXNET_WERROR)
  target_compile_options(flexnet_unit_tests PRIVATE -Werror)
endif()
target_link_libraries(flexnet_unit_tests PRIVATE flexnet_physics GTest::gtest_main)
gtest_discover_tests(flexnet_unit_tests PROPERTIES LABELS unit)

# A Python that has pytest, pandas and matplotlib (the first python3 on PATH may not).
set(FLEXNET_PYTHON "" CACHE FILEPATH "Python interpreter with pytest, pandas and matplotlib")
if(NOT FLEXNET_PYTHON)
  foreach(candidate python3 /usr/bin/python3)
    find_program(_py NAMES ${candidate} NO_CACHE)
    if(_py)
      execute_process(COMMAND "${_py}" -c "import pytest, pandas, matplotlib"
                      RESULT_VARIABLE _missing OUTPUT_QUIET ERROR_QUIET)
      if(_missing EQUAL 0)
        set(FLEXNET_PYTHON "${_py}" CACHE FILEPATH "" FORCE)
        break()
      endif()
    endif()
    unset(_py)
  endforeach()
endif()
if(NOT FLEXNET_PYTHON)
  message(FATAL_ERROR "No Python with pytest, pandas and matplotlib found: "
          "apt-get install python3-pytest python3-pandas python3-matplotlib")
endif()
message(STATUS "Python for tests and postprocessing: ${FLEXNET_PYTHON}")

# One ctest entry per pytest file, so that ctest -j spreads them over the cores.
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/pytest")
file(GLOB FLEXNET_PYTESTS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.py")
foreach(pyfile ${FLEXNET_PYTESTS})
  get_filename_component(dir "${pyfile}" DIRECTORY)
  get_filename_component(name "${pyfile}" NAME_WE)
  add_test(NAME "${dir}/${name}"
           COMMAND "${FLEXNET_PYTHON}" -m pytest -q -p no:cacheprovider -s
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest/${dir}_${name} "${pyfile}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties("${dir}/${name}" PROPERTIES LABELS "${dir}"
                       ENVIRONMENT "LMP_AUTO=$<TARGET_FILE:lmp_auto>" TIMEOUT 1200)
endforeach()
