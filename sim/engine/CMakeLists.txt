# mwf_sim: the simulation loop, its configuration, the scripted driver and the output hash.
mwf_library(mwf_sim SOURCES sim_config.cpp simulation.cpp scripted_driver.cpp output_hash.cpp sim_source.cpp
            LIBS mwf_runner mwf_sim_robot mwf_sim_sensors mwf_scenario mwf_agents mwf_config)
mwf_test(mwf_sim_test SOURCES simulation_test.cpp LIBS mwf_sim)
mwf_test(mwf_sim_scenario_test LABEL scenario SOURCES scenario_run_test.cpp LIBS mwf_sim)
