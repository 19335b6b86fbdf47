# Per-target warning and sanitizer settings, applied to the project's own targets only
# (generated and third-party code keeps its own flags).

function(contimo_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual)
  if(CONTIMO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Sanitizers must cover every object in a process, so they are set globally.
if(CONTIMO_SANITIZE AND CONTIMO_TSAN)
  message(FATAL_ERROR "CONTIMO_SANITIZE and CONTIMO_TSAN cannot be combined")
endif()
if(CONTIMO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CONTIMO_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
