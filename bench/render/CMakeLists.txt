# mwf_render: headless OSMesa canvas in world coordinates, PNG output, map overlays, scene drawing.
mwf_library(mwf_render
  SOURCES image.cpp canvas.cpp canvas_shapes.cpp canvas_grid.cpp canvas_text.cpp font5x7.cpp overlay.cpp scene.cpp
  LIBS mwf_types PkgConfig::OSMESA PNG::PNG)
mwf_test(mwf_render_test LABEL unit SOURCES render_test.cpp LIBS mwf_render)
# scene.png of a simulated run, drawn from what the simulator's PathRecorder kept (sim/record).
mwf_library(mwf_scene_picture SOURCES scene_picture.cpp LIBS mwf_render mwf_sim_record mwf_scenario)
