"""Maneuvers: scripted simulations of a model (zigzag, turning circle, steps, ...)."""
