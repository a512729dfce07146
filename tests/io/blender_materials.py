# Blender's half of blender_materials.sh. Run as
#   blender -b --factory-startup --python blender_materials.py -- make DIR
#   blender -b --factory-startup --python blender_materials.py -- report FILE.obj
# make: a scene of two objects, "Cube" (a cube subdivided once: 24 quads, with UVs and the
# material "Checker" whose colour is an image written here, checker.png) and "Block" (a
# plain cube: 6 quads, material "Plain", Kd 0.2 0.4 0.6), exported as DIR/scene.obj and as
# DIR/gltf/scene.gltf (with its .bin and image beside it).
# report: imports FILE (.obj, .gltf, .glb, .stl, .ply) and prints one line per object and
# per material.
import os
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)

if args[0] == "make":
    folder = args[1]
    image = bpy.data.images.new("checker", 8, 8)
    image.pixels = [(((i // 4) % 8 // 2 + (i // 32) // 2) % 2) * 1.0 if i % 4 != 3 else 1.0 for i in range(8 * 8 * 4)]
    image.filepath_raw = os.path.join(folder, "checker.png")
    image.file_format = "PNG"
    image.save()

    def material(name, colour, image=None):
        m = bpy.data.materials.new(name)
        m.use_nodes = True
        bsdf = m.node_tree.nodes["Principled BSDF"]
        bsdf.inputs["Base Color"].default_value = colour
        if image is not None:
            tex = m.node_tree.nodes.new("ShaderNodeTexImage")
            tex.image = image
            m.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
        return m

    bpy.ops.mesh.primitive_cube_add(location=(0, 0, 0))
    cube = bpy.context.active_object
    cube.name = "Cube"
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.mesh.subdivide(number_cuts=1)
    bpy.ops.object.mode_set(mode="OBJECT")
    cube.data.materials.append(material("Checker", (1, 1, 1, 1), image))

    bpy.ops.mesh.primitive_cube_add(location=(4, 0, 0))
    block = bpy.context.active_object
    block.name = "Block"
    block.data.materials.append(material("Plain", (0.2, 0.4, 0.6, 1)))
    bpy.ops.wm.obj_export(filepath=os.path.join(folder, "scene.obj"), export_materials=True, path_mode="RELATIVE",
                          export_uv=True, export_normals=True)
    # The same scene as glTF with its image in a file of its own (.gltf + .bin + .png).
    os.makedirs(os.path.join(folder, "gltf"), exist_ok=True)
    bpy.ops.export_scene.gltf(filepath=os.path.join(folder, "gltf", "scene.gltf"), export_format="GLTF_SEPARATE")
else:
    path = args[1]
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        bpy.ops.wm.obj_import(filepath=path)
    elif ext in (".gltf", ".glb"):
        # Blender 3.4's glTF add-on still says numpy.bool, which Debian's NumPy (1.24) no
        # longer has: give it the name back for this run.
        import numpy
        if not hasattr(numpy, "bool"):
            numpy.bool = bool
        bpy.ops.import_scene.gltf(filepath=path)
    elif ext == ".stl":
        bpy.ops.import_mesh.stl(filepath=path)
    elif ext == ".ply":
        bpy.ops.import_mesh.ply(filepath=path)
    for o in sorted(bpy.context.scene.objects, key=lambda o: o.name):
        if o.type != "MESH":
            continue
        me = o.data
        per_material = {}
        for p in me.polygons:
            name = me.materials[p.material_index].name if me.materials else "-"
            per_material[name] = per_material.get(name, 0) + 1
        print("OBJECT", o.name, "faces", len(me.polygons), "uv", len(me.uv_layers),
              " ".join("%s=%d" % kv for kv in sorted(per_material.items())))
    for m in sorted(bpy.data.materials, key=lambda m: m.name):
        images = [n.image for n in (m.node_tree.nodes if m.node_tree else []) if n.type == "TEX_IMAGE" and n.image]
        colour = m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value if m.node_tree else (0, 0, 0)
        image_name = (os.path.basename(images[0].filepath) or images[0].name) if images else "-"
        print("MATERIAL", m.name, "image", image_name,
              "loaded", int(bool(images) and images[0].has_data or (bool(images) and images[0].size[0] > 0)),
              "kd %.2f %.2f %.2f" % tuple(colour[:3]))
