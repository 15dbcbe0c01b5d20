# SCIP 2.0 codec and UTM-30LX conversions (mwf_scip); TCP emulator of the sensor (mwf_scip_emulator)
# and TCP client (mwf_scip_client).
find_package(Threads REQUIRED)
mwf_library(mwf_scip SOURCES scip_codec.cpp utm30lx.cpp LIBS mwf_types)
mwf_library(mwf_scip_emulator SOURCES scip_emulator.cpp LIBS mwf_scip Threads::Threads)
mwf_library(mwf_scip_client SOURCES scip_client.cpp LIBS mwf_scip)
mwf_test(mwf_hw_scip_test LABEL unit SOURCES scip_test.cpp LIBS mwf_scip_emulator mwf_scip_client)
mwf_test(mwf_hw_scip_codec_test LABEL unit SOURCES scip_codec_test.cpp LIBS mwf_scip)
