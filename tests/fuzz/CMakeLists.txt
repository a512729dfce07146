# libFuzzer targets (clang, TOPMOD_FUZZ=ON): one per reader and one of operator chains.
# scripts/run_fuzz.sh replays the corpora in corpus/<target>/ and the regression inputs in
# regressions/<target>/, then fuzzes each target for a fixed seed and number of runs.
foreach(reader obj off dlfl gltf glb stl ply)
  add_executable(fuzz_${reader} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${reader} PRIVATE TOPMOD_FUZZ_READER_${reader}=1)
  target_link_libraries(fuzz_${reader} PRIVATE topmod_io)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  topmod_warnings(fuzz_${reader})
endforeach()

add_executable(fuzz_operator_chain fuzz_operator_chain.cpp)
target_link_libraries(fuzz_operator_chain PRIVATE topmod_app)
target_compile_options(fuzz_operator_chain PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_operator_chain PRIVATE -fsanitize=fuzzer)
topmod_warnings(fuzz_operator_chain)

# Images (PNG and JPEG through the one image module).
add_executable(fuzz_png fuzz_image.cpp)
target_link_libraries(fuzz_png PRIVATE topmod_image)
target_compile_options(fuzz_png PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_png PRIVATE -fsanitize=fuzzer)
topmod_warnings(fuzz_png)

# Material libraries (.mtl), as the textured display reads them.
add_executable(fuzz_mtl fuzz_mtl.cpp)
target_link_libraries(fuzz_mtl PRIVATE topmod_render)
target_compile_options(fuzz_mtl PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_mtl PRIVATE -fsanitize=fuzzer)
topmod_warnings(fuzz_mtl)
