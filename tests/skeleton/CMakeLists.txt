shaker_test(skeleton_test
  SOURCES joint_test.cc humanoid_test.cc shape_test.cc character_table_test.cc dofs_test.cc
    humanoid_table_test.cc
  DEPS shaker_skeleton)
