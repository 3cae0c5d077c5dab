"""The road vehicle (thesis 4.2-4.6): parameters -> arrays, the RK4 kernel, its static
equilibrium and stability limit."""
