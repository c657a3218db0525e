"""The coupled time step: the operators (forcing, fluid step, Newton-Euler, lubrication,
collisions, straight-line motion) and the stepper that orders the ones a scene names."""
