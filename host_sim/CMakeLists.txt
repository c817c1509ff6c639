# host_sim: the host implementation of the HAL (Box2D world, kinematic arms, LiDAR, objects,
# scenes, scripted operators) as a static library used by the executable, the onboard
# program's sim robot, the tests and the benchmark; the pictures and the program itself
# (cairo) are a second library on top, so that the world builds where cairo is not there
# (the aarch64 onboard build).
find_library(BOX2D_LIBRARY box2d REQUIRED)
find_path(BOX2D_INCLUDE_DIR box2d/box2d.h REQUIRED)

add_library(teleop_host_sim_world STATIC
  physics_world.cpp
  lidar.cpp
  robot_plant.cpp
  objects.cpp
  core_controller.cpp
  scripted_operator.cpp
  operator_population.cpp
  operator_actions.cpp
  csv_operator.cpp
  scene_registry.cpp
  scenes_curriculum.cpp
  scenes_tasks.cpp
  simulation.cpp
  tick_log.cpp
  run_report.cpp
  output_file.cpp
  cli.cpp
  serve_ros2.cpp
  serve_unitree.cpp
)
# Box2D is a system header: its warnings are not ours.
target_include_directories(teleop_host_sim_world SYSTEM PUBLIC ${BOX2D_INCLUDE_DIR})
target_link_libraries(teleop_host_sim_world PUBLIC teleop_firmware teleop_hal teleop_dds ${BOX2D_LIBRARY})

if(TELEOP_BUILD_HOST_SIM)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  # fontconfig: only to free its caches at exit (cairo's text uses it).
  pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
  # FFmpeg (libavcodec with libx264, libavformat's MP4 muxer, libswscale): --video.
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
  add_library(teleop_host_sim STATIC
    render_topdown.cpp
    render_gui.cpp
    render_png.cpp
    gui_warnings.cpp
    gui_events.cpp
    run_pictures.cpp
    video_writer.cpp
    serve_run.cpp
    app.cpp
  )
  # cairo and fontconfig are system headers: their warnings are not ours.
  target_include_directories(teleop_host_sim SYSTEM PUBLIC ${CAIRO_INCLUDE_DIRS}
                             ${FONTCONFIG_INCLUDE_DIRS} ${FFMPEG_INCLUDE_DIRS})
  target_link_libraries(teleop_host_sim PUBLIC teleop_host_sim_world ${CAIRO_LINK_LIBRARIES}
                        ${FONTCONFIG_LINK_LIBRARIES} ${FFMPEG_LINK_LIBRARIES})

  add_executable(host_sim main.cpp)
  target_link_libraries(host_sim PRIVATE teleop_host_sim)

  add_subdirectory(study)
endif()
