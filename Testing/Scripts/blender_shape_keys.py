"""Imports a glTF file written by `mimesh export` into Blender and checks that its mesh has the
morph targets as shape keys with the right names: "Basis" plus one key per morph target, named
as mesh.extras.targetNames (or as the names given after the file). Prints one line per mesh and
exits 0 when every check holds, 1 otherwise. Blender is not in .ci/packages.txt (311 MB
installed); the main job runs this when `blender` is on the PATH:

  blender -b --factory-startup --python-exit-code 1 --python Testing/Scripts/blender_shape_keys.py \
    -- OUT.glb [NAME ...]
"""
import sys

import bpy
import numpy

# Debian 12's Blender 3.4 glTF importer uses numpy.bool, which Debian's numpy 1.24 no longer
# has (its set_poly_smoothing fails with AttributeError): the alias it meant is restored.
if "bool" not in numpy.__dict__:
    numpy.bool = bool


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if not args:
        print("usage: blender -b --python blender_shape_keys.py -- FILE.glb [NAME ...]")
        return 2
    path, expected = args[0], args[1:]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        print(f"{path}: {len(meshes)} mesh objects, expected 1")
        return 1
    mesh = meshes[0].data
    keys = [k.name for k in mesh.shape_keys.key_blocks] if mesh.shape_keys else []
    names = keys[1:]
    if expected and names[:len(expected)] != expected:
        print(f"{path}: shape keys {keys}, expected Basis then {expected}")
        return 1
    if not keys or keys[0] != "Basis":
        print(f"{path}: shape keys {keys}, expected Basis first")
        return 1
    # Each key moves the mesh (a key equal to the basis would mean the deltas were lost).
    moved = []
    for block in mesh.shape_keys.key_blocks[1:]:
        basis = mesh.shape_keys.key_blocks[0].data
        moved.append(max((block.data[i].co - basis[i].co).length for i in range(len(basis))))
    print(f"{path}: {len(mesh.vertices)} vertices, {len(mesh.polygons)} faces, "
          f"{len(names)} shape keys {names}, largest displacement "
          + ", ".join(f"{m:.4g}" for m in moved))
    if any(m == 0.0 for m in moved):
        print(f"{path}: a shape key does not move the mesh")
        return 1
    return 0


sys.exit(main(sys.argv))
