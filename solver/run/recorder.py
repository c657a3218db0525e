"""What a run records: time series sampled every output.interval steps (and at step 0 and the
end), and fluid snapshots every diagnostics.snapshot_interval steps. Everything recorded lives
in the plain dict `series`, which is what a checkpoint stores and what solver/run/dataset.py
turns into the dataset."""
from __future__ import annotations

import numpy as np

from ..coupling.stepper import Stepper
from .diagnostics import BedDiagnostics


class Recorder:
    def __init__(self, step: Stepper, scene: dict):
        self.step = step
        self.fl = step.fluid
        dg = scene["diagnostics"]
        self.bed = None
        if step.spheres is not None and dg["profiles"]:
            self.bed = BedDiagnostics(self.fl.shape, step.spheres.a, dg["n_top"])
        self.series: dict[str, list] = {}

    def _add(self, **values):
        for k, v in values.items():
            self.series.setdefault(k, []).append(v)

    def sample(self):
        sp = self.step.spheres
        solid = self.bed.solid(sp.x) if self.bed is not None else None
        f = self.fl.sample(solid)
        self._add(t=self.fl.time, mass=f["mass"], energy=f["energy"], umax=f["umax"], ux=f["ux"], uy=f["uy"],
                  rho_z=f["rho_z"], mom=f["mom"])
        if sp is None:
            return
        self._add(px=sp.x.copy(), pv=sp.v.copy(), pw=sp.w.copy(), pF=self.step.F.copy(), pT=self.step.T.copy(),
                  pdu=sp.du.copy(),
                  res=np.nan if self.step.residual is None else self.step.residual,
                  ncoll=self.step.n_collisions)
        if self.bed is not None:
            prof = {"ux_interstitial": f["ux_interstitial"], **self.bed.sample(sp.x, sp.v, sp.w)}
            mob = sp.free
            self._add(**prof, bed_height=self.bed.bed_height(sp.x),
                      kp=float(0.5 * (sp.v[mob] ** 2).sum(axis=1).mean()) if mob.any() else 0.0)

    def snapshot(self):
        """Pressure c_s^2 (rho - 1) and velocity on the mid y-plane."""
        rho, u = self.fl.y_plane(self.fl.ny // 2)
        self._add(snap_t=self.fl.time, snap_p=(rho - 1.0) / 3.0, snap_u=u)
