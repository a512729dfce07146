# Tests of src/render: camera and picking math, the incremental draw arrays, and
# off-screen renders through OSMesa checked by silhouettes and colours.
topmod_test(render_tests
  SOURCES
    camera_test.cpp
    picking_test.cpp
    draw_data_test.cpp
    offscreen_test.cpp
    labels_test.cpp
    texture_image_test.cpp
    display_features_test.cpp
  LIBS topmod_render_offscreen topmod_ops)
