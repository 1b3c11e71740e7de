#!/usr/bin/python3
"""Validates scenes against schema/scene.schema.json.

Every comparisons/scenes/*.json and every tests/model/data/good/*.json must be valid; the
bad fixtures whose defect JSON Schema can express must be rejected. Exit status 0 when all
of that holds, 1 otherwise (each failure printed).
"""
import argparse
import json
import pathlib
import sys

import jsonschema

# tests/model/data/bad fixtures the schema must reject.
REJECTED_BY_SCHEMA = [
    "unknown_key_top", "unknown_key_camera", "unknown_key_light", "unknown_key_material",
    "unknown_key_object", "unknown_key_shape", "missing_camera", "fov_0", "fov_180",
    "fov_190", "fov_string", "width_0", "width_16385", "width_fraction", "eye_two_numbers",
    "up_zero", "near_zero", "max_trace_depth_65", "viewer_unknown", "background_negative",
    "ior_zero", "shininess_negative", "roughness_zero", "f0_one", "f0_and_ior",
    "ct_ior_negative", "attenuation_all_zero", "attenuation_unknown", "mixed_light_styles",
    "directional_attenuation", "directional_zero", "light_without_type", "empty_materials",
    "empty_objects", "object_without_material", "shading_unknown", "stacks_one",
    "scale_zero", "rotate_axis_zero", "matrix_not_affine", "matrix_and_scale",
    "sphere_transform", "sphere_flat", "analytic_obj", "file_normals_cube",
    "checker_cells_negative", "environment_none_extra", "texture_unknown_type",
    "texture_one_color", "texture_color_negative", "texture_size_zero",
    "texture_without_colors", "unknown_key_texture", "ior_huge", "ct_ior_tiny", "ct_ior_huge",
    "shininess_huge", "roughness_tiny", "attenuation_k0_tiny", "attenuation_k2_huge",
    "shape_type_number", "shape_type_null", "shape_type_array", "colour_huge", "intensity_huge",
]
# Defects only the loader can see: they relate two values, need the OBJ file, or are below
# the level of JSON values (syntax, duplicate keys, a number that overflows a double).
LOADER_ONLY = [
    "unknown_material", "eye_equals_target", "up_parallel", "far_below_near",
    "minor_radius_too_big", "singular_matrix", "missing_obj", "file_normals_partial",
    "obj_index_out_of_range", "malformed", "number_overflow", "duplicate_key", "uv_sphere_huge",
]


def load(path, failures):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        failures.append(f"{path}: cannot read: {error}")
        return None


# A .json beside the scenes that holds none of a scene's required keys is not a scene (the
# suite's gate list, for example) and is skipped; anything with one of them is checked.
SCENE_KEYS = ("camera", "materials", "objects")


def is_scene(document):
    return not isinstance(document, dict) or any(k in document for k in SCENE_KEYS)


def check_valid(validator, paths, failures, skipped=None):
    checked = 0
    for path in paths:
        scene = load(path, failures)
        if scene is None:
            continue
        if skipped is not None and not is_scene(scene):
            skipped.append(path.name)
            continue
        errors = sorted(validator.iter_errors(scene), key=lambda e: list(e.absolute_path))
        for error in errors:
            pointer = "/" + "/".join(str(p) for p in error.absolute_path)
            failures.append(f"{path}: {pointer}: {error.message}")
        checked += 1
    return checked


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--schema", type=pathlib.Path, required=True)
    parser.add_argument("--scenes", type=pathlib.Path, required=True)
    parser.add_argument("--data", type=pathlib.Path, required=True)
    args = parser.parse_args()

    failures = []
    schema = json.loads(args.schema.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)

    # The suite's scenes: the folder may be empty, but every .json in it must be read.
    scene_files = sorted(args.scenes.glob("*.json")) if args.scenes.is_dir() else []
    skipped = []
    checked = check_valid(validator, scene_files, failures, skipped)
    print(f"{checked} of {len(scene_files)} files in {args.scenes} checked as scenes"
          + (f" (not scenes: {', '.join(skipped)})" if skipped else ""))

    good = sorted((args.data / "good").glob("*.json"))
    if not good:
        failures.append(f"{args.data / 'good'}: no fixtures found")
    check_valid(validator, good, failures)

    bad_dir = args.data / "bad"
    present = {p.stem for p in bad_dir.glob("*.json")}
    listed = set(REJECTED_BY_SCHEMA) | set(LOADER_ONLY)
    for name in sorted(present - listed):
        failures.append(f"{bad_dir / name}.json: not classified in check_schema.py")
    for name in sorted(listed - present):
        failures.append(f"{bad_dir / name}.json: listed in check_schema.py but missing")
    for name in REJECTED_BY_SCHEMA:
        path = bad_dir / f"{name}.json"
        scene = load(path, failures) if path.exists() else None
        if scene is not None and validator.is_valid(scene):
            failures.append(f"{path}: accepted by the schema, expected a rejection")

    for failure in failures:
        print(failure, file=sys.stderr)
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
