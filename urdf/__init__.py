"""Per-subject URDF arm models (generator only: text in, text out)."""
from .generator import MODELS, INERTIA_CHOICES, ArmLayout, layout, generate_urdf

__all__ = ["MODELS", "INERTIA_CHOICES", "ArmLayout", "layout", "generate_urdf"]
