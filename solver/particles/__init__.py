"""The spheres (paper Sec. III): their state and Newton-Euler update (`spheres`), where a scene
puts them (`layout`), the neighbour search (`neighbours`), the collision law (`collision_law`),
event prediction and the event loop (`events`), event-driven motion over a step (`advance`),
radial lubrication (`lubrication`), bed generation (`bed`) and the scene checks (`checks`).
Importing this package imports none of its modules: the checks stay free of numba."""
