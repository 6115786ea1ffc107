# Cluster glyphs: k-means++ (data/kmeans.h) and the glyphs that stand for groups (scene/cluster/clusters.h).
vol_add_test(vol_cluster_tests SOURCES clusters/kmeans_test.cpp clusters/cluster_glyph_test.cpp clusters/cluster_cli_test.cpp clusters/auto_cluster_test.cpp
             LIBS vol_render_cpu vol_io GTest::gmock nlohmann_json::nlohmann_json)
add_dependencies(vol_cluster_tests volumetrics)
