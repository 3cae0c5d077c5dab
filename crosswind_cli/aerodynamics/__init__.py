"""Aerodynamic coefficient models (thesis 3.5.4, 4.3.3; 6.4.1; 8.4): cubic yaw polynomials.

The vehicle's quasi-steady coefficients (thesis 4.3.3, equations 4.42 and 4.43), the moving
vehicle's influence on the deck's static coefficients (6.4.1, equations 6.16 to 6.21) and the
tower's shielding of the vehicle (8.4, equations 8.5 to 8.8).
"""

from .coefficients import evaluate_coefficients, pack_coefficients

__all__ = ["evaluate_coefficients", "pack_coefficients"]
