# compare/ringfrag-compare on synthetic histories with an analytic velocity (check_compare.py
# says what each check asserts and where its expected value comes from).
get_filename_component(ringfrag_compare_tool ${CMAKE_CURRENT_SOURCE_DIR}/../../compare/ringfrag-compare
                       ABSOLUTE)
foreach(check scaled window hoop missing fragments help)
  add_test(NAME compare.ringfrag_compare_${check}
           COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py
                   ${ringfrag_compare_tool} ${CMAKE_CURRENT_BINARY_DIR}/${check} ${check})
  set_tests_properties(compare.ringfrag_compare_${check} PROPERTIES TIMEOUT 120)
endforeach()
# compare/lattice_symmetry.py on constructed fragment lists (check_lattice_symmetry.py).
add_test(NAME compare.lattice_symmetry
         COMMAND ${RINGFRAG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_lattice_symmetry.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/lattice_symmetry)
set_tests_properties(compare.lattice_symmetry PROPERTIES TIMEOUT 120)
