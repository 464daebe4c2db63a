# Speed against the peer in the same process (not a test: no times are asserted).
add_executable(bench_mc mc_vs_flying_edges.cpp)
target_link_libraries(bench_mc PRIVATE isomesh_mesher isomesh_io isomesh_volume isomesh_field isomesh_core isomesh_peers
  benchmark::benchmark TBB::tbb isomesh_build_options)
# The MRI head of the data cache (scripts/fetch_data.sh).
target_compile_definitions(bench_mc PRIVATE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")
# Empty-space skipping on against off in the ray marcher.
add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE isomesh_render isomesh_volume isomesh_field isomesh_core
  benchmark::benchmark TBB::tbb isomesh_build_options)

# mc33 against mc, alternating in one process (best of N).
add_executable(bench_mc33_ratio mc33_ratio.cpp)
target_link_libraries(bench_mc33_ratio PRIVATE isomesh_mesher isomesh_io isomesh_volume isomesh_field isomesh_core TBB::tbb isomesh_build_options)
target_compile_definitions(bench_mc33_ratio PRIVATE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")

# Block skipping in the dense mesher on the scans of the data cache.
add_executable(bench_block_skip block_skip.cpp)
target_link_libraries(bench_block_skip PRIVATE isomesh_mesher isomesh_io isomesh_volume isomesh_core
  benchmark::benchmark TBB::tbb isomesh_build_options)
target_compile_definitions(bench_block_skip PRIVATE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")

# The sparse path against the dense one: time and peak memory (peak_memory.cpp
# is the isomesh command's resident-set sampler, compiled in here too).
add_executable(bench_sparse sparse_vs_dense.cpp ${PROJECT_SOURCE_DIR}/apps/isomesh/peak_memory.cpp)
target_link_libraries(bench_sparse PRIVATE isomesh_mesher isomesh_volume isomesh_field isomesh_core
  benchmark::benchmark TBB::tbb isomesh_build_options)

# The generated inputs of the whole-process benchmark (bench/end_to_end.sh).
add_executable(bench_make_volumes make_volumes.cpp)
target_link_libraries(bench_make_volumes PRIVATE isomesh_io isomesh_volume isomesh_field isomesh_core TBB::tbb isomesh_build_options)
target_compile_definitions(bench_make_volumes PRIVATE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")
# The large input of the streaming benchmark (bench/streaming.sh), written layer by layer.
add_executable(bench_make_large_volume make_large_volume.cpp)
target_link_libraries(bench_make_large_volume PRIVATE isomesh_io isomesh_volume isomesh_field isomesh_core TBB::tbb isomesh_build_options)
target_compile_definitions(bench_make_large_volume PRIVATE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")

# Label maps against VTK's discrete flying edges and marching cubes (the AAL
# atlas of the data cache).
add_executable(bench_labels labels_vs_discrete_flying_edges.cpp)
target_link_libraries(bench_labels PRIVATE isomesh_mesher isomesh_io isomesh_core isomesh_peers isomesh_peers_discrete
  benchmark::benchmark TBB::tbb isomesh_build_options)
target_compile_definitions(bench_labels PRIVATE ISOMESH_DATA_DIR="${ISOMESH_DATA_DIR}")
