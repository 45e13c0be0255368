"""signnav: semantic robot navigation that reads room numbers and signs."""
__version__ = "0.1.0"
