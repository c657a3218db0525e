"""The CUDA emitter (solver/backends/cuda/codegen.py) specialises as the CPU's does; that its kernel
computes the CPU's step is tested under the simulator (tests/cuda_sim) and that it compiles for
the device by solver/ptxcheck.py."""
import ast

from solver.backends.cuda import codegen


def test_the_cuda_kernel_is_specialised_to_the_grid_and_the_forcing():
    src = codegen.generate((6, 5, 7), "none", "float32", 1.25, 0.9)
    ast.parse(src)
    body = src.split("def stream_collide")[1]
    assert "Fx" not in body and "uF3" not in body and "field[" not in body
    assert "NX = 6" in src and "NY = 5" in src and "NZ = 7" in src and "DT = np.float32" in src
    field = codegen.generate((6, 5, 7), "field", "float64", 1.25, 0.9)
    assert "uF3" in field and "DT(field[2, z, y, x])" in field
    # 19 pulls and 19 stores, each population once
    assert body.count("pull(h_in, ") == 19 and body.count("h_out[") == 19
