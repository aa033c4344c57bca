"""Post-processing: grid fields, interface contours and lengths."""
from .fields import (contour_length, contour_lines, grid_field,  # noqa: F401
                     polygon_area_centroid, real_particles)
