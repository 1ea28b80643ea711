#!/usr/bin/env python3
"""Lists the C++ functions under the given folders that are longer than a limit.

    scripts/function-lengths.py [--max N] [--all] DIR...

A function's length is counted from the line its signature starts on to its closing brace,
comments and blank lines included (what a reader scrolls through). Functions are found by brace
matching on the source with comments, strings and character literals blanked out: a block opened
directly inside a namespace, class, struct or extern block whose header holds a parameter list is a
function; lambdas and nested blocks count toward the function around them. Exit status 1 when a
function is longer than --max (default 120), so that the check can run as a test.
"""
import argparse
import os
import re
import sys

CONTAINER = re.compile(r'\b(namespace|class|struct|union|enum|extern\s+"C")\b')


def blank(text):
    """The text with comments, string and character literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            out.append(' ' * (j - i))
            i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = ')' + m.group(1) + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            j = min(n, j + 1)
            out.append(' ' * (j - i))
            i = j
        else:
            out.append(c)
            i += 1
    return ''.join(out)


def functions(path):
    """(name, first line, last line) of each function defined in the file."""
    code = blank(open(path, encoding='utf-8').read())
    # Preprocessor lines are not code.
    code = '\n'.join(' ' * len(l) if l.lstrip().startswith('#') else l for l in code.split('\n'))
    found = []
    stack = []  # (kind, start offset)
    header_start = 0  # offset where the text before the next '{' begins
    for i, c in enumerate(code):
        if c in ';}':
            if c == '}' and stack:
                kind, start, name = stack.pop()
                if kind == 'function':
                    found.append((name, code.count('\n', 0, start) + 1, code.count('\n', 0, i) + 1))
            if not stack or stack[-1][0] != 'function':
                header_start = i + 1
        elif c == '{':
            inside_function = any(kind == 'function' for kind, _, _ in stack)
            header = code[header_start:i]
            container = CONTAINER.search(header)
            if inside_function:
                stack.append(('block', i, ''))
            elif container and ('(' not in header or header.index('(') > container.start()):
                stack.append(('container', i, ''))
                header_start = i + 1
            elif '(' in header:
                lead = len(header) - len(header.lstrip())
                m = re.search(r'([~\w:]+)\s*\(', header)
                stack.append(('function', header_start + lead, m.group(1) if m else '?'))
            else:  # an initializer list or an aggregate at namespace scope
                stack.append(('block', i, ''))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--max', type=int, default=120)
    ap.add_argument('--all', action='store_true', help='list every function, longest first')
    ap.add_argument('dirs', nargs='+')
    args = ap.parse_args()
    rows = []
    for d in args.dirs:
        for root, _, files in os.walk(d):
            for f in files:
                if f.endswith(('.cpp', '.hpp', '.h', '.cc')):
                    p = os.path.join(root, f)
                    rows += [(last - first + 1, p, first, name) for name, first, last in functions(p)]
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    long_ = [r for r in rows if r[0] > args.max]
    for n, p, first, name in (rows if args.all else long_):
        print(f'{n:5d}  {p}:{first}  {name}', flush=True)
    if not args.all:
        print(f'{len(long_)} function(s) over {args.max} lines in {len(rows)}', file=sys.stderr)
    return 1 if long_ else 0


if __name__ == '__main__':
    sys.exit(main())
