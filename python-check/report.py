"""The harness's report: the table of rows by kind, the measured coverage,
and the closing ``N passed, N failed`` line.

Coverage is measured: each row records the package functions its cases
entered (``rows.Row.run``); ``coverage_map.LIBRARY`` maps those to library
items; the public library functions that no row reaches are printed. The
figure is ``reached / public`` over ``pub fn`` items of ``src/`` (the binary
excluded), with accessors and constructors (``new``, ``wavelengths``,
``len``…) counted apart, since they are exercised by every row that builds
a value.
"""

from __future__ import annotations

import os
import re
import sys

from rows import KINDS, Row

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

#: Accessors and builders: checked through the rows that use them.
TRIVIAL = {
    "new", "start", "end", "interval", "wavelengths", "values", "len", "name", "from_name",
    "with_interpolator", "with_extrapolator", "interpolator", "extrapolator", "labels",
    "n_columns", "range", "aliases", "title", "publication", "source", "file", "kind",
    "columns", "column", "default", "fmt", "is_empty",
}


def public_functions():
    """`Type::name` or `module::name` for every `pub fn` in src/ (not the binary)."""
    import re

    found = set()
    src = os.path.join(ROOT, "src")
    for dirpath, _, files in os.walk(src):
        if os.path.join("src", "bin") in dirpath:
            continue
        for f in files:
            if not f.endswith(".rs"):
                continue
            module = os.path.splitext(f)[0]
            if module == "mod":
                module = os.path.basename(dirpath)
            impl = None
            depth = 0
            impl_depth = None
            in_tests = False
            for line in open(os.path.join(dirpath, f), encoding="utf-8"):
                stripped = line.strip()
                if stripped.startswith("#[cfg(test)]"):
                    in_tests = True
                m = re.match(r"impl(?:<[^>]*>)?\s+(?:[\w:<>, ]+\s+for\s+)?([A-Z]\w*)", stripped)
                if m and impl is None and not stripped.startswith("impl std::") and " for " not in stripped:
                    impl, impl_depth = m.group(1), depth
                m = re.match(r"pub(?:\(crate\))?\s+(?:const\s+)?fn\s+(\w+)", stripped)
                if m and not stripped.startswith("pub(crate)") and not in_tests:
                    found.add(f"{impl}::{m.group(1)}" if impl else f"{module}::{m.group(1)}")
                depth += line.count("{") - line.count("}")
                if impl is not None and depth <= impl_depth:
                    impl = None
    return found


def package_functions():
    """Every C function of the package, named as ``rows`` records them."""
    import tristimulus._tristimulus as ext

    names = set()

    def walk(module, prefix):
        for key in dir(module):
            if key.startswith("_"):
                continue
            obj = getattr(module, key)
            if type(obj).__name__ == "builtin_function_or_method":
                names.add(prefix + key)
            elif isinstance(obj, type) and obj.__module__.startswith("tristimulus"):
                for attr, value in vars(obj).items():
                    if not attr.startswith("_") and type(value).__name__ in (
                            "method_descriptor", "classmethod_descriptor", "builtin_function_or_method",
                            "staticmethod"):
                        names.add(f"{prefix}{obj.__name__}.{attr}")
            elif type(obj).__name__ == "module" and obj.__name__.startswith(ext.__name__ + "."):
                walk(obj, prefix + key + ".")

    walk(ext, "")
    return names


def coverage(rows):
    """(a row recording the map's own consistency, lines to print)."""
    from coverage_map import LIBRARY

    check = Row("coverage map (every call a row makes is mapped to real library items)",
                "python-check/coverage_map.py against src/ and the package", 0.0,
                kind="self-consistency")
    public = public_functions()
    called = set()
    for row in rows:
        called |= row.calls
    unmapped = sorted(called - set(LIBRARY))
    if unmapped:
        check.fail(f"package functions called but not in coverage_map.LIBRARY: {', '.join(unmapped)}")
    unknown = sorted({item for items in LIBRARY.values() for item in items} - public)
    if unknown:
        check.fail(f"coverage_map items that are not public library functions: {', '.join(unknown)}")
    package = package_functions()
    stale = sorted(set(LIBRARY) - package)
    if stale:
        check.fail(f"coverage_map keys that are not package functions: {', '.join(stale)}")
    check.cases = len(LIBRARY)
    check.errors_checked = len(LIBRARY)  # consistency checks, not values
    reached = set()
    for name in called:
        reached |= set(LIBRARY.get(name, []))
    trivial = {f for f in public if f.split("::")[1] in TRIVIAL}
    counted = public - trivial
    no_row = sorted(counted - reached)
    uncalled = sorted(package - called)
    lines = [
        f"coverage: {len(counted & reached)} of {len(counted)} public library functions are "
        f"reached by a row through the package ({len(trivial)} accessors and constructors "
        "counted apart)",
        f"library functions no row reaches ({len(no_row)}): {', '.join(no_row) or 'none'}",
        f"package functions no row calls ({len(uncalled)} of {len(package)}): "
        f"{', '.join(uncalled) or 'none'}",
    ]
    summary = {"reached": len(counted & reached), "public": len(counted),
               "package_called": len(package & called), "package": len(package)}
    return check, lines, summary


# The generated summary lives in docs/validation.md, beside the description of
# the harness; `--update-docs` rewrites it (`--update-readme`, its name when
# the block lived in README.md, still works).
VALIDATION = os.path.join(ROOT, "docs", "validation.md")
VALIDATION_NAME = "docs/validation.md"
UPDATE_FLAGS = ("--update-docs", "--update-readme")
SUMMARY_START = "<!-- harness-summary: written by `python3 python-check/harness.py --update-docs` -->"
SUMMARY_END = "<!-- /harness-summary -->"


def summary_text(rows, summary):
    kinds = {k: sum(r.kind == k for r in rows) for k in KINDS}
    cases = sum(r.cases for r in rows)
    values = sum(r.compared for r in rows)
    errors = sum(r.errors_checked for r in rows)
    return (f"{len(rows)} rows of functions ({kinds['colour-science']} against colour-science, "
            f"{kinds['independent']} against independent references, "
            f"{kinds['self-consistency']} self-consistency), {cases} cases, {values} values "
            f"compared and {errors} expected errors checked by their message; coverage: "
            f"{summary['reached']} of {summary['public']} public library functions reached "
            f"through the package, {summary['package_called']} of {summary['package']} package "
            "functions called.")


def summary_row(rows, summary, argv, all_families):
    """A row that fails when docs/validation.md's generated summary is not this run's."""
    row = Row(f"{VALIDATION_NAME}'s harness summary is this run's", f"the {VALIDATION_NAME} "
              "block between harness-summary markers", 0.0, kind="self-consistency")
    text = summary_text(rows, summary)
    try:
        with open(VALIDATION, encoding="utf-8") as f:
            page = f.read()
    except OSError as e:
        row.fail(f"cannot read {VALIDATION_NAME}: {e}")
        return row
    if SUMMARY_START not in page or SUMMARY_END not in page:
        row.fail(f"{VALIDATION_NAME} has no harness-summary block (the line {SUMMARY_START})")
        return row
    head, rest = page.split(SUMMARY_START, 1)
    current, tail = rest.split(SUMMARY_END, 1)
    if not all_families:
        row.note = "not checked: only some families ran"
        row.errors_checked = 1
        return row
    if current.strip() != text:
        if any(flag in argv for flag in UPDATE_FLAGS):
            with open(VALIDATION, "w", encoding="utf-8", newline="\n") as f:
                f.write(head + SUMMARY_START + "\n" + text + "\n" + SUMMARY_END + tail)
            row.note = "rewritten"
        else:
            row.fail("stale; run python3 python-check/harness.py --update-docs (this run: "
                     f"{text})")
    row.cases = row.errors_checked = 1
    return row


def finish(rows, argv, all_families=True):
    """Print the table and coverage; return the exit status."""
    check, coverage_lines, summary = coverage(rows)
    summary_check = summary_row(rows, summary, argv, all_families)
    rows = rows + [check, summary_check]
    header = ["function", "reference", "cases", "values", "max abs err", "max rel err",
              "max err/scale", "tolerance", "verdict"]
    failed = 0
    verdicts = {}
    for row in rows:
        ok, reasons = row.verdict()
        verdicts[id(row)] = (ok, reasons)
        failed += not ok
    tables = {}
    for row in rows:
        ok, _ = verdicts[id(row)]
        compared = str(row.compared) if row.compared else f"{row.errors_checked} err"
        tables.setdefault(row.kind, []).append([
            row.name, row.reference, str(row.cases), compared, f"{row.max_abs:.3g}",
            f"{row.max_rel:.3g}", f"{row.max_scaled:.3g}",
            f"{row.tolerance:.0e}" if row.tolerance else "0 (exact)", "pass" if ok else "FAIL"])
    everything = [r for t in tables.values() for r in t]
    widths = [max(len(r[i]) for r in everything + [header]) for i in range(len(header))]
    titles = {"colour-science": "Against colour-science",
              "independent": "Against independent references (closed forms, scipy, exact "
                             "arithmetic, published tables)",
              "self-consistency": "Self-consistency (the library against itself or the identity)"}
    for kind in KINDS:
        if kind not in tables:
            continue
        print(f"\n{titles[kind]}: {len(tables[kind])} rows")
        print(" | ".join(h.ljust(w) for h, w in zip(header, widths)))
        print("-+-".join("-" * w for w in widths))
        for r in tables[kind]:
            print(" | ".join(c.ljust(w) for c, w in zip(r, widths)))
    print()
    for row in rows:
        ok, reasons = verdicts[id(row)]
        for reason in reasons[:5]:
            print(f"FAIL {row.name}: {reason}")
        if row.note:
            print(f"note {row.name}: {row.note}")
        if row.bound:
            print(f"bound {row.name} ({row.tolerance:g}): {row.bound}")
    print()
    for line in coverage_lines:
        print(line)
    counts = {k: len(v) for k, v in tables.items()}
    print(f"\nrows: {counts.get('colour-science', 0)} against colour-science, "
          f"{counts.get('independent', 0)} against independent references, "
          f"{counts.get('self-consistency', 0)} self-consistency")
    print(f"\n{len(rows) - failed} passed, {failed} failed")
    return 1 if failed else 0
