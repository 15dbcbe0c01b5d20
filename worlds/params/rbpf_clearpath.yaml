# rbpf settings of Clearpath's stock GMapping launch for its indoor robots (jackal_navigation,
# launch/include/gmapping.launch; dingo_navigation's gmapping_demo.launch includes a file of the same
# name, which we could not read). The paper (Sec. III) maps at 0.02 m, this launch's `delta` and not
# GMapping's 0.05 m default, on a Clearpath Dingo-O, but does not list its GMapping parameters; these
# are the vendor's, not fitted to our worlds. Keys GMapping and the launch agree on (sigma, kernelSize,
# lstep, astep, iterations, lsigma, ogain, lskip, minimumScore, resampleThreshold, the likelihood
# sampling ranges) keep our defaults, which are GMapping's.
#   mwf run SCENARIO --slam-config worlds/params/rbpf_clearpath.yaml
#   mwf slam LOG --config worlds/params/rbpf_clearpath.yaml
particles: 10            # particles
linear_update_m: 0.1     # linearUpdate
angular_update_rad: 0.05 # angularUpdate
max_urange_m: 5.0        # maxUrange: beams longer than this only clear space up to it
max_range_m: 10.0        # maxRange: beams longer than this are not used at all
motion: {srr: 0.01, srt: 0.02, str: 0.01, stt: 0.02}  # srr, srt, str, stt
