# shellcheck shell=bash
# What runs on the GPU machine, sourced by bench/prebuild_gpu.sh (built here) and bench/run_gpu.sh
# (built there, or the prebuilt binaries checked against it), so that the two cannot drift apart.
# The default build's targets:
gpu_targets=(porosph-bench gpu-roofline validation_tests multiphase_tests gpu_unit_tests porosph)
# The build of the loops compiled into the CUDA sweeps only on request, for the part 'variants'
# (its porosph-bench only):
gpu_variant_options=(-DPOROSPH_GPU_X_ORDER_SWEEP=ON -DPOROSPH_GPU_ROW_MASK_SWEEP=ON)
