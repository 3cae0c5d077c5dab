"""Sweeps (thesis 4.7.2, 9.2): point ids, planning, the grid, critical and fragility kinds,
execution and the journal."""
