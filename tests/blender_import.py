# Blender's own glTF importer on kouxing's export: the shape keys named from extras.targetNames,
# and the weights animation as an action on them, with a key per frame and the jaw's curve as
# kouxing wrote it. Run by tests/blender_test.sh:
#   blender -b --factory-startup --python tests/blender_import.py -- FILE.glb FRAMES MAX_JAW
import sys

import numpy as np

if not hasattr(np, "bool"):  # Blender 3.4's importer still says np.bool (removed in NumPy 1.24)
    np.bool = bool

import bpy

path, frames, max_jaw = sys.argv[sys.argv.index("--") + 1:]
frames, max_jaw = int(frames), float(max_jaw)
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
keyed = [o for o in bpy.data.objects if o.type == "MESH" and o.data.shape_keys]
assert keyed, "no mesh with shape keys"
failures = []
for o in keyed:
    blocks = o.data.shape_keys.key_blocks
    names = [b.name for b in blocks]
    if "jawOpen" not in names or "kouxing_pc01" not in names:
        failures.append(f"{o.name}: shape keys {names[:4]}…")
        continue
    animation = o.data.shape_keys.animation_data
    if not animation or not animation.action:
        failures.append(f"{o.name}: no action on its shape keys")
        continue
    curve = next((c for c in animation.action.fcurves if c.data_path == 'key_blocks["jawOpen"].value'), None)
    if curve is None:
        failures.append(f"{o.name}: no curve for jawOpen")
        continue
    # every key of every shape within 0 … 1, where Blender's sliders clamp them
    for c in animation.action.fcurves:
        keys = [k.co[1] for k in c.keyframe_points]
        if keys and (min(keys) < 0 or max(keys) > 1):
            failures.append(f"{o.name}: {c.data_path} goes outside 0 … 1 ({min(keys)} … {max(keys)})")
    values = [k.co[1] for k in curve.keyframe_points]
    if len(values) != frames or abs(max(values) - max_jaw) > 1e-3 or values[0] != 0:
        failures.append(f"{o.name}: jawOpen has {len(values)} keys up to {max(values):.4f} (wanted {frames} up to {max_jaw:.4f})")
print(f"blender: {len(keyed)} meshes with shape keys ({len(keyed[0].data.shape_keys.key_blocks) - 1} each, "
      f"{', '.join(b.name for b in keyed[0].data.shape_keys.key_blocks[1:4])}, …), their actions keyed per frame")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
