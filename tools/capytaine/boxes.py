"""The wetted surface of a box hull for the Capytaine generators of this folder.

capytaine.mesh_parallelepiped(...).immersed_part() keeps the faces lying ON the free surface, so a box whose deck is at
z = 0 keeps its deck as hull panels (and generate_lid() then finds no waterline): this keeps the faces below z = 0 only.
"""
import capytaine as cpt
import numpy as np


def wetted_box(size, center, resolution, name):
    """Faces of the box mesh (size, center, resolution as mesh_parallelepiped) whose centres lie below z = 0."""
    box = cpt.mesh_parallelepiped(size=size, center=center, resolution=resolution, name=name)
    return box.extract_faces(np.where(box.faces_centers[:, 2] < -1e-6)[0])
