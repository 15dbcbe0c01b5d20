mwf_library(mwf_sim_physics SOURCES physics_world.cpp beam_sweep.cpp LIBS mwf_types box2d::box2d Eigen3::Eigen)
mwf_test(mwf_sim_physics_test SOURCES beam_sweep_test.cpp LIBS mwf_sim_physics)
