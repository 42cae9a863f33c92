shaker_module(skeleton
  SOURCES joint.cc ball_socket.cc shape.cc character_model.cc character_table.cc
          forward_kinematics.cc dofs.cc humanoid.cc rigid_body.cc
  DEPS shaker_core)
