# Warnings on for every breakwave target; the build stays warning-free.
function(breakwave_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion-null)
endfunction()
