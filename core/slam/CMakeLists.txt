# Each SLAM back end (grid utilities, rbpf, graph) is one sub-folder with its own CMakeLists.txt.
mwf_add_subfolders()
