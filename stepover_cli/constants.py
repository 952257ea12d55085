"""Physical constants (SI)."""

GRAVITY = 9.81
"""m/s^2: the gravity of the cart-table model, the multibody ZMP and the simulation (the value
of jrl-walkgen's cart model, src/PreviewControl/PreviewControl.cpp)."""
