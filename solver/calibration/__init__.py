"""Hydrodynamic-radius calibration (Ladd 1994; paper Sec. III, third paragraph): the table that
maps a forcing and an input radius a_g to the hydrodynamic radius a (`table`, config only, what
a scene check reads), apart from the measurement that makes its entries (`measure`, which runs
the fluid and the immersed boundary)."""
