"""python -m cli ... is the same as plan-lift ..."""
from .main import entry

entry()
