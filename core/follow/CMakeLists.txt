mwf_library(mwf_follow SOURCES pid.cpp target_selector.cpp safety.cpp follower.cpp follower_config.cpp
            LIBS mwf_types mwf_config)
mwf_test(mwf_follow_test SOURCES pid_test.cpp target_selector_test.cpp safety_test.cpp follower_test.cpp
         LIBS mwf_follow)
