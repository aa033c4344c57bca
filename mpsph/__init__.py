"""mpsph: multiphase SPH schemes of the IMP PAN school on top of PySPH."""
__version__ = '0.1.0'
