# Spectra (Debian libspectra-dev): the implicitly restarted Arnoldi eigensolver, header-only.
find_package(spectra 1.0 REQUIRED CONFIG)
whirl_add_plugin(damped_state_space
  SOURCES StateSpace.cpp FeRotor.cpp QuadraticEigen.cpp WindowCover.cpp
  LIBS Spectra::Spectra
  ENTRY plugin_entry.cpp)
# Complex arithmetic without the C99 Annex G NaN/inf recovery (a library call per complex
# product or quotient): every matrix this plugin factors is equilibrated to O(1) entries, far
# from the overflow range the careful formulas guard against. ~2x on the band solves.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(damped_state_space_obj PRIVATE -fcx-limited-range)
endif()
