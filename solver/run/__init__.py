"""Running a scene: the time loop (`loop`), what is sampled (`recorder`, with the on-the-fly bed
diagnostics of `diagnostics`), the dataset built from it (`dataset`), checkpoints (`checkpoint`)."""
