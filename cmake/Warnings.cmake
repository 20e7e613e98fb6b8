# seamster_warnings(target): the project's warning set, errors when SEAMSTER_WERROR is on (CI).
function(seamster_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
 -Wimplicit-fallthrough)
  if(SEAMSTER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
