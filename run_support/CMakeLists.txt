# What both solvers need to run that is not constitutive: checkpoint files and their archive,
# the command line, atomic output files, the stop signal, the ring's dimensions and the history
# columns and mid-wall sampling both solvers report.
file(GLOB RINGFRAG_RUN_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ringfrag_run_support STATIC ${RINGFRAG_RUN_SUPPORT_SOURCES})
target_link_libraries(ringfrag_run_support PUBLIC ringfrag_materials)
set_target_properties(ringfrag_run_support PROPERTIES POSITION_INDEPENDENT_CODE ON)
