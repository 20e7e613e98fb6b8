# Use ccache when it is installed: rebuilds after a branch switch cost seconds, not minutes.
find_program(SEAMSTER_CCACHE ccache)
if(SEAMSTER_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SEAMSTER_CCACHE})
endif()
