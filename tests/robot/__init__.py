"""Tests of the robot layer (a package, so that its tests share conftest.py helpers)."""
