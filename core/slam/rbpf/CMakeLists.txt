# GMapping-class RBPF SLAM back end (Grisetti, Stachniss, Burgard 2007).
mwf_library(mwf_slam_rbpf
  SOURCES motion_model.cpp gaussian_proposal.cpp resampling.cpp scan_matcher.cpp relocalization.cpp parallel_for.cpp rbpf_config.cpp rbpf_slam.cpp
  LIBS mwf_slam_grid mwf_config mwf_types Threads::Threads)
mwf_test(mwf_slam_rbpf_test LABEL unit
  SOURCES scan_matcher_test.cpp relocalization_test.cpp parallel_for_test.cpp gaussian_proposal_test.cpp resampling_test.cpp rbpf_config_test.cpp rbpf_slam_test.cpp
  LIBS mwf_slam_rbpf)
