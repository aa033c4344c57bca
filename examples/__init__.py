"""mpsph validation cases (installed as ``mpsph.examples``); run with ``mpsph run NAME``."""
