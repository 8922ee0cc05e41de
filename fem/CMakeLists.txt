# The deal.II FE cross-verification model (issue 4). deal.II was built without -march=native;
# its headers are compiled here with the library's flags only, so vectorised deal.II types keep
# one layout on both sides.
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS -Wall -Wextra)

# The hexahedron kinematics, meshes and the element failure rule are plain Eigen (unit-tested
# without deal.II).
add_library(ringfrag_hexahedron STATIC hexahedron.cpp mesh.cpp erosion.cpp fragments.cpp)
target_link_libraries(ringfrag_hexahedron PUBLIC ringfrag_materials ringfrag_run_support)

# The scenes register themselves from fem/scenes/*.cpp: `ringfrag_fem` links the archive whole
# (shared_materials/CMakeLists.txt says why). Link it, not the archive.
file(GLOB RINGFRAG_FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/run.cpp ${CMAKE_CURRENT_SOURCE_DIR}/outputs.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint.cpp)
add_library(ringfrag_fem_archive STATIC ${RINGFRAG_FEM_SOURCES})
target_link_libraries(ringfrag_fem_archive PUBLIC ringfrag_hexahedron ${DEAL_II_LIBRARIES_RELEASE})
target_include_directories(ringfrag_fem_archive SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
target_compile_definitions(ringfrag_fem_archive PUBLIC ${DEAL_II_USER_DEFINITIONS})
add_library(ringfrag_fem INTERFACE)
target_link_libraries(ringfrag_fem INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ringfrag_fem_archive>")

add_executable(ringfrag-fem ${PROJECT_SOURCE_DIR}/tools/ringfrag_fem.cpp)
target_link_libraries(ringfrag-fem PRIVATE ringfrag_fem)
target_compile_definitions(ringfrag-fem PRIVATE RINGFRAG_PYTHON="${RINGFRAG_PYTHON}"
                                                RINGFRAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
