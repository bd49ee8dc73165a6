"""buoysim from Python: the scene loader, statics, simulation, sweeps, videos, figures,
ParaView export, fits and assessments (locally or on a Dask cluster) of the buoysim command
line, calling the same C++ code.

    import buoysim
    scene = buoysim.load("scenes/paper.yaml", set={"waves.height_m": 2})
    run = buoysim.simulate(scene, duration=120)
    run.time, run.nodes, run.top_tension, run.summary

Units are SI (s, m, N); Z is positive down from the mean surface, node 0 is the buoy's
bottom and the last node the anchor.
"""

from ._buoysim import (  # noqa: F401
    Run,
    Scene,
    SceneError,
    Statics,
    UsageError,
    export_vtk,
    figures,
    fit,
    load,
    render,
    simulate,
    statics,
    sweep,
)
from .assessment import assess  # noqa: F401

__all__ = ["Run", "Scene", "SceneError", "Statics", "UsageError", "assess", "export_vtk", "figures", "fit", "load", "render",
           "simulate", "statics", "sweep"]
