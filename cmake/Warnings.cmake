# seamster_warnings(target): the project's warning set, errors when SEAMSTER_WERROR is on (CI).
function(seamster_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           -Wimplicit-fallthrough
                                           # GCC 12 reports false "maybe uninitialized" on Eigen's
                                           # fixed-size vectors at -O2 (GCC bug 105562 and relatives).
                                           -Wno-maybe-uninitialized)
  if(SEAMSTER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
