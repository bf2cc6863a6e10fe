# Interface target carrying the project's warning and sanitizer flags; every asymov target links it.
add_library(asymov_warnings INTERFACE)
add_library(asymov::warnings ALIAS asymov_warnings)
target_compile_options(asymov_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(ASYMOV_WERROR)
  target_compile_options(asymov_warnings INTERFACE -Werror)
endif()
if(ASYMOV_SANITIZE)
  target_compile_options(asymov_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(asymov_warnings INTERFACE -fsanitize=address,undefined)
endif()
