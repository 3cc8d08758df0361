//! Asset export: marching cubes, mesh cleaning, texture baking and PLY/OBJ/glTF/env-map writers.
