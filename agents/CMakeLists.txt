# Each sub-folder with a CMakeLists.txt is one library (and its tests).
mwf_add_subfolders()
