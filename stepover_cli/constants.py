"""Physical constants (SI)."""

GRAVITY = 9.81
"""m/s^2, the standard gravity the cart-table model, the multibody ZMP and the simulation use (as in the cart model of
jrl-walkgen, src/PreviewControl/PreviewControl.cpp)."""
