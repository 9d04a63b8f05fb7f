# One folder = one shared-object plugin. Plugins depend only on the kernel's public headers
# and on support/, the static helpers several plugins share (no plugin folder owns them).
add_subdirectory(support)
add_subdirectory(element_euler_distributed)
add_subdirectory(element_myklestad_lumped)
add_subdirectory(bearing_linear)
add_subdirectory(search_spline)
add_subdirectory(search_newton)
add_subdirectory(bearing_table)
add_subdirectory(bearing_ball)
add_subdirectory(bearing_fluid_film)
add_subdirectory(integrator_cvode)
add_subdirectory(damped_seed_newton)
add_subdirectory(damped_state_space)
