# Material-point tools: the driver that runs one material point through a loading path, the
# calibration of hardening constants and the failure-strain search (library part, used by the
# tools and the tests), and the ringfrag-material and ringfrag-calibrate programs.
file(GLOB RINGFRAG_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/material_point/*.cpp)
add_library(ringfrag_material_driver STATIC ${RINGFRAG_DRIVER_SOURCES})
target_link_libraries(ringfrag_material_driver PUBLIC ringfrag_materials ringfrag_run_support)

add_executable(ringfrag-material ringfrag_material.cpp)
target_link_libraries(ringfrag-material PRIVATE ringfrag_material_driver)
target_compile_definitions(ringfrag-material PRIVATE RINGFRAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    RINGFRAG_PYTHON="${RINGFRAG_PYTHON}")
add_executable(ringfrag-calibrate ringfrag_calibrate.cpp)
target_link_libraries(ringfrag-calibrate PRIVATE ringfrag_material_driver)
