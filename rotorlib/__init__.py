"""rotorlib: the rotor-bearing model of 'Modelling and simulation of mechanical fault in rotating
machinery using MATLAB and Simulink', its derivation, simulation, spectra and fault sweeps.

Data flows one way: parameters -> matrices -> state space -> response -> spectra -> figures.
"""

from .parameters import ASSUMPTIONS, DOFS, READINGS, Parameters
from .matrices import MODELS, System, assemble
from .statespace import StateSpace, state_space
from .modal import Modes, modes

__all__ = [
    "ASSUMPTIONS", "DOFS", "READINGS", "Parameters",
    "MODELS", "System", "assemble",
    "StateSpace", "state_space",
    "Modes", "modes",
]
__version__ = "0.1.0"
