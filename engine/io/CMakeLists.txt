# The io module: BVH import (parser, joint maps, retargeting, resampling, footsteps), BVH and
# MJCF export, motion as MuJoCo joint trajectories (qpos/qvel as CSV or NPY, contact labels), and
# the glTF export of animated characters and solids.
shaker_module(io
  SOURCES bvh.cc joint_map.cc legs.cc retarget.cc rest_frame.cc rest_alignment.cc leaf_calibration.cc source_pose.cc frame_placement.cc frame_passes.cc floor_level.cc frame_range.cc leg_fit.cc resample.cc footsteps.cc import_bvh.cc bvh_writer.cc
          mjcf.cc mjcf_layout.cc joint_trajectory.cc contact_labels.cc number_text.cc npy.cc
          output_files.cc motion_export.cc
          gltf_scene.cc gltf_shape_mesh.cc gltf_buffer.cc gltf_animation.cc gltf_writer.cc
  DEPS shaker_clip shaker_skeleton shaker_core)
# What makes an import engine material, kept apart so that the BVH fuzzer's build needs neither
# the ik module (Eigen) nor the style module: --clean's plant pinning through the constraint
# engine, the style export, and the quality metrics of imported motion.
shaker_module(io_adopt
  SOURCES pin_plants.cc bridged_contacts.cc nail_ramps.cc floor_lift.cc path_nail.cc heel_pitch.cc pop_repair.cc pop_resolve.cc foot_pops.cc style_export.cc
    import_quality.cc
  DEPS shaker_io shaker_ik shaker_style shaker_quality)
