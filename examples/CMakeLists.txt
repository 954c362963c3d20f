# Examples of the plug-in points, built and tested like a user's own code:
# they use only the installed headers of the libraries (gdl/sim/...).
if(TARGET gdl_sim)
  add_subdirectory(custom_gait)
endif()
