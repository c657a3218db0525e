"""Both backends are the Backend of solver/backends/protocol.py: every operation the models call,
with the Protocol's parameter names (a backend that drops one, renames a parameter or hides it
behind *args fails here), their reference's point operations PointKernels, and each one's
forcing step a SphereForcing."""
import inspect

import pytest

from solver.backends.cpu import CpuBackend
from solver.backends.cpu.forcing import BlockForcing
from solver.backends.cpu.points import CpuPoints
from solver.backends.cuda import CudaBackend
from solver.backends.cuda.forcing import DeviceForcing
from solver.backends.cuda.points import CudaPoints
from solver.backends.protocol import Backend, PointKernels, SphereForcing

OPERATIONS = [n for n, v in vars(Backend).items() if callable(v) and not n.startswith("_")]
POINT_OPERATIONS = [n for n, v in vars(PointKernels).items() if callable(v) and not n.startswith("_")]


def _params(fn):
    return [p for p in inspect.signature(fn).parameters if p != "self"]


def test_the_protocol_names_the_models_operations():
    # coarse: a backend answers for the fluid step, the forcing step and the reductions; the
    # reference's one-operation-at-a-time kernels are its `points`, apart
    assert {"stream_collide", "moments", "sphere_forcing", "stability", "total"} <= set(OPERATIONS)
    assert not set(OPERATIONS) & set(POINT_OPERATIONS)
    assert {"spread", "interpolate", "plane_order", "residual"} <= set(POINT_OPERATIONS)


@pytest.mark.parametrize("cls", [CpuBackend, CudaBackend], ids=["cpu", "cuda"])
def test_a_backend_has_every_operation_with_its_signature(cls):
    for name in OPERATIONS:
        fn = getattr(cls, name, None)
        assert callable(fn), f"{cls.__name__} lacks {name}"
        assert _params(fn) == _params(getattr(Backend, name)), f"{cls.__name__}.{name}"


@pytest.mark.parametrize("cls", [BlockForcing, DeviceForcing], ids=["cpu", "cuda"])
def test_a_forcing_step_is_a_sphere_forcing(cls):
    assert _params(cls.force) == _params(SphereForcing.force)
    # the kernels the bench times one by one: methods (cpu) or launches configured once (cuda)
    made = inspect.getsource(cls.__init__)
    for k in cls.KERNELS:
        assert callable(getattr(cls, k, None)) or f"self.{k} = " in made, f"{cls.__name__}.{k}"
    assert cls.KERNELS and len(set(cls.KERNELS)) == len(cls.KERNELS)


@pytest.mark.parametrize("backend, cls", [(CpuBackend, CpuPoints), (CudaBackend, CudaPoints)], ids=["cpu", "cuda"])
def test_a_backends_points_are_the_point_kernels_with_their_signatures(backend, cls):
    assert isinstance(backend.points, cls) and isinstance(backend.points, PointKernels)
    for name in POINT_OPERATIONS:
        fn = getattr(cls, name, None)
        assert callable(fn), f"{cls.__name__} lacks {name}"
        assert _params(fn) == _params(getattr(PointKernels, name)), f"{cls.__name__}.{name}"
