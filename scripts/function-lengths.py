#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 100 lines) in the given folders.

    /usr/bin/python3 scripts/function-lengths.py [--limit 100] [--top N] DIR_OR_FILE...

A function is a brace block at namespace or class level whose header (the text since the last
';', '{' or '}') has a parameter list and is not a namespace, class, struct, enum, union or an
initialised variable. Its length counts the lines from the header's first line to the closing
brace. Comments, strings and preprocessor lines are blanked first, so braces inside them do not
count. Exit status 1 if any function is over the limit (the style rule of the README: no function
over 100 lines in sph/, fem/, shared_materials/, run_support/ or tools/).
"""
import argparse
import pathlib
import re
import sys

NOT_FUNCTIONS = re.compile(r"^\s*(template\s*<.*>\s*)?(namespace|class|struct|enum|union|extern)\b",
                           re.S)


def blank_comments_and_strings(text):
    """Replaces comments, string and character literals and preprocessor lines by spaces,
    keeping the newlines (so line numbers stay)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i) or (c == "#" and (i == 0 or text[i - 1] == "\n")):
            j = text.find("\n", i)
            j = n if j < 0 else j
            while c == "#" and j > 0 and text[j - 1] == "\\":  # continued macro
                k = text.find("\n", j + 1)
                j = n if k < 0 else k
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, length in lines) of each function in the file."""
    text = blank_comments_and_strings(path.read_text(errors="replace"))
    found, stack, header_start = [], [], 0
    for i, c in enumerate(text):
        if c == "{":
            header = text[header_start:i]
            in_function = any(kind == "function" for kind, _, _ in stack)
            is_function = (not in_function and "(" in header and ")" in header
                           and not NOT_FUNCTIONS.match(header)
                           and not re.search(r"=\s*$", header.split(")")[-1]))
            start = header_start + len(header) - len(header.lstrip())
            name = re.findall(r"([\w:~<>]+)\s*\(", header)
            stack.append(("function" if is_function else "block", start, name[0] if name else "?"))
            header_start = i + 1
        elif c == "}":
            if stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    first = text.count("\n", 0, start) + 1
                    last = text.count("\n", 0, i) + 1
                    found.append((name, first, last - first + 1))
            header_start = i + 1
        elif c == ";":
            header_start = i + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+")
    parser.add_argument("--limit", type=int, default=100)
    parser.add_argument("--top", type=int, default=0, help="also list the N longest functions")
    args = parser.parse_args()
    files = []
    for p in map(pathlib.Path, args.paths):
        files += sorted(p.rglob("*.[ch]pp")) if p.is_dir() else [p]
    rows = [(length, str(f), first, name) for f in files for name, first, length in functions(f)]
    rows.sort(reverse=True)
    over = [r for r in rows if r[0] > args.limit]
    for length, f, first, name in (rows[:args.top] if args.top else over):
        print(f"{length:5d} lines  {f}:{first}  {name}")
    print(f"{len(rows)} functions in {len(files)} files; {len(over)} over {args.limit} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
