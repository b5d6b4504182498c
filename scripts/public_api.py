"""Counts the public items of a rustdoc JSON file and the paths to each.

    python3 scripts/public_api.py quadshade.json [--list]
"""
import collections
import json
import sys


def kind(item):
    return next(iter(item["inner"]))


def main():
    doc = json.load(open(sys.argv[1]))
    index = doc["index"]
    local = [v for v in index.values() if v.get("crate_id") == 0]
    counts = collections.Counter(
        kind(v) for v in local
        if v.get("visibility") == "public" or kind(v) in ("variant", "struct_field")
    )
    print(f"public items: {sum(counts.values())} ({', '.join(f'{k} {n}' for k, n in sorted(counts.items()))})")

    paths = collections.defaultdict(set)

    def walk(module_id, prefix, seen):
        for child in index[str(module_id)]["inner"]["module"]["items"]:
            item = index.get(str(child))
            if item is None:
                continue
            if kind(item) == "use":
                use = item["inner"]["use"]
                target = use.get("id")
                if target is None or str(target) not in index:
                    continue
                if use.get("is_glob"):
                    if kind(index[str(target)]) == "module" and target not in seen:
                        walk(target, prefix, seen | {target})
                    continue
                name, child = use["name"], target
            else:
                name = item.get("name")
            paths[child].add(f"{prefix}::{name}")
            if kind(index[str(child)]) == "module" and child not in seen:
                walk(child, f"{prefix}::{name}", seen | {child})

    walk(doc["root"], "quadshade", {doc["root"]})
    named = {k: p for k, p in paths.items()
             if kind(index[str(k)]) in ("struct", "enum", "trait", "type_alias", "function", "constant")}
    many = {k: p for k, p in named.items() if len(p) > 1}
    outside = {k: {x for x in p if "::prelude::" not in x} for k, p in named.items()}
    many_outside = {k: p for k, p in outside.items() if len(p) > 1}
    print(f"named items: {len(named)}; by more than one path: {len(many)}, "
          f"not counting the prelude: {len(many_outside)}")
    if "--list" in sys.argv:
        for p in sorted(sorted(p) for p in many.values()):
            print("  " + "  ".join(p))


if __name__ == "__main__":
    main()
