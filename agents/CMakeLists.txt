# Pedestrians: routes, gait, scripted walkers, leader and bystanders (pure kinematics, no Box2D).
mwf_library(mwf_agents SOURCES route.cpp route_follower.cpp gait.cpp crowd.cpp LIBS mwf_types Eigen3::Eigen)
mwf_test(mwf_agents_test SOURCES route_test.cpp gait_test.cpp crowd_test.cpp LIBS mwf_agents)
