# One folder per module of architecture.md, in dependency order.
add_subdirectory(core)
add_subdirectory(skeleton)
add_subdirectory(clip)
add_subdirectory(style)
add_subdirectory(ik)
add_subdirectory(motion)
add_subdirectory(script)
add_subdirectory(quality)
add_subdirectory(physics)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(io)

# Everything the app links: every module library.
add_library(shaker_engine INTERFACE)
target_link_libraries(shaker_engine INTERFACE shaker_io_adopt shaker_io shaker_render shaker_scene shaker_physics shaker_quality
                                             shaker_script shaker_motion shaker_ik shaker_style
                                             shaker_clip shaker_skeleton shaker_core)

add_subdirectory(app)
