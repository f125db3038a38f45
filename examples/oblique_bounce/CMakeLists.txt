add_executable(oblique_bounce oblique_bounce.c)
target_link_libraries(oblique_bounce PRIVATE epcontact m)
