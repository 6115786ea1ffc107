# The performance protocol's logic (bench/protocol) and `volumetrics bench --path` end to end.
vol_add_test(vol_bench_tests SOURCES bench/protocol_test.cpp LIBS vol_bench_protocol)
add_dependencies(vol_bench_tests volumetrics)
