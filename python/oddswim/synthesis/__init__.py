"""The optimal synthesis (the paper's first open question), from its anchor: the sub-Riemannian
problem on the Cartan group, whose cut time is known, and the bridge to the swimmer.

On the Cartan group (:mod:`oddswim.synthesis.cartan`), in the canonical model ``xdot = u1``,
``ydot = u2``, ``zdot = (x u2 - y u1) / 2``, ``vdot = u2 (x^2 + y^2) / 2``,
``wdot = -u1 (x^2 + y^2) / 2`` with unit speed (H = 1/2), a normal geodesic from the identity is
given by its pendulum at t = 0: ``theta0``, ``c0``, ``alpha >= 0`` and ``beta``, so that
``theta' = c``, ``c' = -alpha sin(theta - beta)``.

* :func:`cartan_geodesic`: the states (theta, c, x, y, z, v, w) along a geodesic.
* :func:`cartan_exponential`: the exponential map in closed form, through Jacobi's elliptic
  functions, for many geodesics at once (:mod:`oddswim.synthesis.exponential`).
* :func:`cartan_conjugate_time`: the first zero of the Jacobian of the endpoint map, from
  Jacobi fields carried as jets.
* :func:`cartan_maxwell_candidates`, :func:`cartan_maxwell_time`: the zeros of z and of
  ``V = x v + y w - (x^2 + y^2) z / 2``, each tested by integrating the reflected geodesic.
* :func:`cartan_cut_time`: the first Maxwell time of the reflections, which Ardentov and
  Hakavuori (ESAIM: COCV, 2022) prove is the cut time.
* :func:`cartan_times`: all of them for many covectors at once, in parallel.
* :func:`sachkov_maxwell_time_z`: the closed form of the first Maxwell time of z on
  oscillating pendulums, an independent check on the integrated one.

The bridge (:mod:`oddswim.synthesis.bridge`, :mod:`oddswim.synthesis.sphere`):

* :func:`cartan_isomorphism`: the exact graded isomorphism that maps the nilpotent model at the
  straight shape (:func:`oddswim.structure.nilpotent`) onto the canonical Cartan frame;
  :func:`nilpotent_geodesic` integrates that model's normal geodesics, :func:`dilate` is the
  group's dilation and :func:`nilpotent_sphere` samples the model's sphere and its cut points.

The full model, with the drift (:mod:`oddswim.synthesis.full`):

* :func:`full_conjugate_times`: the first conjugate times of the energy problem's normal
  extremals from the straight shape at rest;
* :func:`deformation`: those times in the dilation's scaling, against the amplitude, with
  their limit (the Cartan value through the isomorphism) and the fitted rate;
* :func:`full_front`: the ends of many extremals of one length at amplitude eps (the wave
  front, which holds the sphere), beside the nilpotent model's front, their eps -> 0 limit.

Which extremal is optimal, target by target (:mod:`oddswim.synthesis.targets`):

* :func:`target_synthesis`: over a grid of targets, the cheapest of the local minima that the
  direct method reaches from many starts and by continuation, against ``steer``'s default.

Times on the Cartan group are in the geodesic's arc length. A straight line (strata C4, C5, C7)
is optimal for all time: its times are ``math.inf``. See ``docs/synthesis.md`` for the method
and its limits.
"""

from __future__ import annotations

from .bridge import WEIGHTS, CartanIsomorphism, cartan_isomorphism, chi_frame_change, dilate, nilpotent_geodesic
from .cartan import (STRAIGHT, CartanTimes, MaxwellCandidate, cartan_conjugate_time, cartan_cut_time,
                     cartan_geodesic, cartan_maxwell_candidates, cartan_maxwell_time, cartan_stratum, cartan_times,
                     sachkov_maxwell_time_z)
from .exponential import cartan_exponential
from .cli import add_arguments, main, run_cli
from .full import Deformation, deformation, full_conjugate_times
from .front import FullFront, full_front, unit_speed_covectors
from .sphere import NilpotentSphere, nilpotent_sphere
from .targets import TargetSynthesis, target_synthesis

__all__ = ["MaxwellCandidate", "CartanTimes", "cartan_stratum", "cartan_geodesic", "cartan_exponential",
           "cartan_maxwell_candidates", "cartan_times", "cartan_conjugate_time", "cartan_maxwell_time",
           "cartan_cut_time", "sachkov_maxwell_time_z", "CartanIsomorphism", "cartan_isomorphism",
           "nilpotent_geodesic", "chi_frame_change", "NilpotentSphere", "nilpotent_sphere", "dilate",
           "full_conjugate_times", "Deformation", "deformation", "FullFront", "full_front", "unit_speed_covectors", "TargetSynthesis", "target_synthesis"]
