"""Registry of mpsph schemes: ``@register_scheme`` adds a class under its ``name``."""
SCHEMES = {}


def register_scheme(cls):
    """Class decorator: register a :class:`pysph.sph.scheme.Scheme` subclass."""
    if cls.name in SCHEMES:
        raise ValueError(f"scheme name {cls.name!r} already registered")
    SCHEMES[cls.name] = cls
    return cls


from .wcsph import Phase, ThetaWCSPHScheme  # noqa: E402,F401
