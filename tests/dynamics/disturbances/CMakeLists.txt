# tests for dynamics/disturbances/
magsim_add_test(dynamics_gravity_gradient_test gravity_gradient_test.cpp LIBS magsim_disturbances)
