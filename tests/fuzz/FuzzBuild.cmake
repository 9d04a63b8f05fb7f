# Included by the top-level CMakeLists.txt when WHIRL_FUZZ=ON (scripts/fuzz.sh configures it):
# the libFuzzer build. Only the libraries the readers need are built, as static libraries,
# instrumented for coverage (fuzzer-no-link), AddressSanitizer and UndefinedBehaviorSanitizer;
# the sanitizer and libFuzzer runtimes are linked into the fuzz executables only.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "WHIRL_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# -O1 -g1 after the build type's flags (they win): line tables for the reports, a quick build.
# Debug build type, so assert(), Eigen's index checks and toml++'s assertions stay on, and
# libstdc++'s container checks (_GLIBCXX_ASSERTIONS) turn an out-of-range operator[] into an abort.
add_compile_options(-O1 -g1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
  -fno-sanitize-recover=undefined -D_GLIBCXX_ASSERTIONS)
add_link_options(-fsanitize=address,undefined)

# toml++ compiled here from its headers (instrumented like the readers) instead of Debian's
# uninstrumented libtomlplusplus.so: undefined behaviour inside toml++ is what TomlGuard.cpp
# must keep out, so the fuzzer has to see it.
add_library(whirl_fuzz_toml STATIC ${CMAKE_CURRENT_LIST_DIR}/TomlImplementation.cpp)
target_compile_definitions(whirl_fuzz_toml PUBLIC TOML_HEADER_ONLY=0)
target_compile_features(whirl_fuzz_toml PUBLIC cxx_std_17)

# Only the kernel sources the readers need, as one static library (compiling all of sdk, rotor,
# isolator and io instrumented takes ~16 min on two cores; these take ~3). A missing source
# shows as an undefined reference when the fuzz targets link: add it here.
set(_k ${PROJECT_SOURCE_DIR}/kernel)
add_library(whirl_fuzz_readers STATIC
  ${_k}/sdk/src/core/Error.cpp
  ${_k}/sdk/src/core/Files.cpp
  ${_k}/sdk/src/core/NumberText.cpp
  ${_k}/sdk/src/core/Params.cpp
  ${_k}/sdk/src/core/Units.cpp
  ${_k}/sdk/src/element/ElementTransfer.cpp
  ${_k}/sdk/src/search/DampedEigenStrategy.cpp
  ${_k}/rotor/src/Pedestal.cpp
  ${_k}/rotor/src/RotorModel.cpp
  ${_k}/isolator/src/IsolatedMassModel.cpp
  ${_k}/isolator/src/SixDofTypes.cpp
  ${_k}/io/src/IsolatedMassReader.cpp
  ${_k}/io/src/ModelKeys.cpp
  ${_k}/io/src/ModelReader.cpp
  ${_k}/io/src/StudySettings.cpp
  ${_k}/io/src/TomlGuard.cpp
  ${_k}/io/src/TomlTable.cpp
  ${_k}/io/src/deck/CardFields.cpp
  ${_k}/io/src/deck/CardLayout.cpp
  ${_k}/io/src/deck/CardStream.cpp
  ${_k}/io/src/deck/Deck.cpp
  ${_k}/io/src/deck/DeckLevelTwo.cpp
  ${_k}/io/src/deck/DeckReader.cpp
  ${_k}/io/src/deck/DeckStudy.cpp
  ${_k}/io/src/deck/DeckToWhirl.cpp)
target_include_directories(whirl_fuzz_readers PUBLIC
  ${_k}/sdk/include ${_k}/rotor/include ${_k}/isolator/include ${_k}/io/include)
target_link_libraries(whirl_fuzz_readers PUBLIC Eigen3::Eigen
  PRIVATE whirl_fuzz_toml Boost::headers Boost::program_options)
add_library(whirl::fuzz_readers ALIAS whirl_fuzz_readers)

add_subdirectory(tests/fuzz)
