# Cluster glyphs: k-means++ (data/kmeans.h) and the glyphs that stand for groups (scene/clusters.h).
vol_add_test(vol_cluster_tests SOURCES clusters/kmeans_test.cpp clusters/cluster_glyph_test.cpp LIBS vol_render_cpu)
