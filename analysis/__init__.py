"""Analysis of solver datasets (netCDF / xarray). Reads datasets only: never imports `solver`,
so it runs on archived results and the solver may change freely."""
