# Robot model tests (label dynamics): the HRP-2-like URDF and its robot description, checked with
# urdfdom and a small forward kinematics of their own (independent of framework/model), and loaded in
# MuJoCo to prove that an independent engine accepts every inertia.
find_package(urdfdom REQUIRED)          # Debian's liburdfdom-dev: urdfdom::urdfdom_model
find_package(tinyxml2 REQUIRED)         # tinyxml2::tinyxml2, for the robot description file
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)

set(hrp2_dir ${PROJECT_SOURCE_DIR}/robots/hrp2)

add_library(stride_test_urdf_fk STATIC urdf_tree.cpp)
target_include_directories(stride_test_urdf_fk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stride_test_urdf_fk PUBLIC urdfdom::urdfdom_model Eigen3::Eigen PRIVATE stride_compile_options)

function(stride_robot_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE stride_test_urdf_fk GTest::gtest_main stride_compile_options)
  target_compile_definitions(${name} PRIVATE STRIDE_HRP2_DIR="${hrp2_dir}")
  gtest_discover_tests(${name} PROPERTIES LABELS dynamics DISCOVERY_TIMEOUT 30)
endfunction()

stride_robot_test(test_hrp2_urdf test_hrp2_urdf.cpp)

stride_robot_test(test_hrp2_description test_hrp2_description.cpp)
target_link_libraries(test_hrp2_description PRIVATE tinyxml2::tinyxml2)

if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  stride_robot_test(test_hrp2_mujoco test_hrp2_mujoco.cpp)
  target_include_directories(test_hrp2_mujoco PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(test_hrp2_mujoco PRIVATE ${MUJOCO_LIBRARY})
  target_compile_definitions(test_hrp2_mujoco PRIVATE STRIDE_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")
else()
  message(WARNING "MuJoCo (libmujoco-dev) not found: the MuJoCo check of the HRP-2 URDF is not built")
endif()
