# libFuzzer targets for the input loaders (fuzz/README.md). Configured only with
# -DHSCELL_FUZZ=ON and clang: scripts/fuzz does both, in build-fuzz/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HSCELL_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz does)")
endif()

# Coverage feedback must come from the loaders, not only from the targets: the libraries are
# compiled with the fuzzer's coverage instrumentation and the sanitizers too. Every program
# linking them (hscell, the tests) then links the sanitizer runtimes, so the whole of this build
# folder still builds; the fuzz targets alone get libFuzzer's main.
set(HSCELL_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
foreach(lib hscell_common hscell_dem hscell_fitting hscell_continuum hscell_campaign)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${HSCELL_FUZZ_SANITIZERS})
  target_link_options(${lib} INTERFACE ${HSCELL_FUZZ_SANITIZERS})
endforeach()

add_custom_target(fuzz)
function(hscell_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${HSCELL_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${HSCELL_FUZZ_SANITIZERS})
  add_dependencies(fuzz ${name})
endfunction()

hscell_fuzz_target(fuzz_scene LIBS hscell_dem)
hscell_fuzz_target(fuzz_campaign LIBS hscell_campaign)
hscell_fuzz_target(fuzz_csv LIBS hscell_fitting hscell_common)
hscell_fuzz_target(fuzz_lammps LIBS hscell_dem)
