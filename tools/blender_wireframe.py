# The baseline auxmesh's lattice is measured against: Blender's Wireframe modifier, headless.
#   blender -b --python tools/blender_wireframe.py -- BOWTIES.obj OUT.stl THICKNESS_MM
# Prints one JSON line: the seconds the modifier took (evaluation of the modified mesh) and
# the triangle count. Settings as a user would pick for printing: even thickness, boundary
# struts closed, faces replaced by the wireframe.
import bpy, json, sys, time

src, dst, thickness = sys.argv[sys.argv.index("--") + 1:][:3]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.wm.obj_import(filepath=src, forward_axis="Y", up_axis="Z")
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
modifier = obj.modifiers.new("wireframe", "WIREFRAME")
modifier.thickness = float(thickness)
modifier.use_even_offset = True
modifier.use_boundary = True
modifier.use_replace = True
modifier.offset = 0.0  # centred on the surface, like auxmesh's struts

start = time.perf_counter()
depsgraph = bpy.context.evaluated_depsgraph_get()
evaluated = obj.evaluated_get(depsgraph)
mesh = evaluated.to_mesh()
seconds = time.perf_counter() - start
mesh.calc_loop_triangles()
triangles = len(mesh.loop_triangles)
evaluated.to_mesh_clear()

bpy.ops.export_mesh.stl(filepath=dst, use_selection=True, use_mesh_modifiers=True, ascii=False)
print(json.dumps({"blender_wireframe_seconds": seconds, "triangles": triangles}))
