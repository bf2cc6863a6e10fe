# Interface target carrying the project's warning and sanitizer flags; every asymov target links it.
add_library(asymov_warnings INTERFACE)
add_library(asymov::warnings ALIAS asymov_warnings)
target_compile_options(asymov_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict false positives inside libstdc++'s string operator+ at -O2/-O3
# (GCC bug 105329); keep the warning but never fail the build on it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(asymov_warnings INTERFACE -Wno-error=restrict)
endif()
if(ASYMOV_WERROR)
  target_compile_options(asymov_warnings INTERFACE -Werror)
endif()
if(ASYMOV_SANITIZE)
  target_compile_options(asymov_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(asymov_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(ASYMOV_BUILD_FUZZERS)  # every library instrumented for libFuzzer; the harnesses add its main
  target_compile_options(asymov_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                   -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(asymov_warnings INTERFACE -fsanitize=address,undefined)
endif()
# Exported with the libraries (they link it PRIVATE, so consumers only see its link options).
set_target_properties(asymov_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS asymov_warnings EXPORT asymov-targets COMPONENT development)

# GCC 12 reports -Wmaybe-uninitialized false positives inside libstdc++'s <regex> (std::function in
# the NFA) when building with the sanitizers; keep the warning, never fail the sanitizer build on it.
# Applied by the targets that use <regex> (asymov_transport, plan_test), so that the rest keeps -Werror.
set(ASYMOV_REGEX_WARNING_EXCEPTION "")
if(ASYMOV_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(ASYMOV_REGEX_WARNING_EXCEPTION -Wno-error=maybe-uninitialized)
endif()
