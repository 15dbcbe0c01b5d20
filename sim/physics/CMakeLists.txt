mwf_library(mwf_sim_physics SOURCES physics_world.cpp LIBS mwf_types box2d::box2d Eigen3::Eigen)
