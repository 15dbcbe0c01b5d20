# CARMEN log reader/writer (gzip through zlib).
mwf_library(mwf_carmen SOURCES carmen_reader.cpp carmen_writer.cpp LIBS mwf_types ZLIB::ZLIB)
