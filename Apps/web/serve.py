#!/usr/bin/env python3
"""Serves the MIMesh morph viewer (this folder) with a glTF file of `mimesh export` as
model.glb and three.js from the npm package .ci/build.sh installs (build/tools), on
localhost only:

  python3 Apps/web/serve.py OUT.glb [--port 8000] [--tools build/tools]
  # then open http://localhost:8000/ (add ?weights=0.2,0.3,0.5 to start at a blend)

A .gltf is served with its .bin beside it. Nothing else is served.
"""
import argparse
import functools
import http.server
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent


class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                      ".js": "text/javascript", ".glb": "model/gltf-binary", ".gltf": "model/gltf+json"}

    def __init__(self, *args, model, three, **kwargs):
        self.model = model
        self.three = three
        super().__init__(*args, directory=str(HERE), **kwargs)

    def translate_path(self, path):
        path = path.split("?", 1)[0].split("#", 1)[0]
        if path.startswith("/three/"):
            return str(self.three / path[len("/three/"):])
        if path == "/model.glb" or path == "/model.gltf":
            return str(self.model)
        if path == "/" + self.model.with_suffix(".bin").name:
            return str(self.model.with_suffix(".bin"))
        return super().translate_path(path)

    def log_message(self, *args):
        pass


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model", type=pathlib.Path, help="a .glb or .gltf of mimesh export")
    parser.add_argument("--port", type=int, default=8000)
    parser.add_argument("--tools", type=pathlib.Path, default=HERE.parent.parent / "build" / "tools",
                        help="where .ci/build.sh installed the npm packages")
    args = parser.parse_args()
    three = (args.tools / "node_modules" / "three").resolve()
    if not (three / "build" / "three.module.js").exists():
        sys.exit(f"serve.py: three.js is not in {three}: run .ci/build.sh (it installs it there)")
    if not args.model.is_file():
        sys.exit(f"serve.py: {args.model}: no such file")
    handler = functools.partial(Handler, model=args.model.resolve(), three=three)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), handler)
    name = "model.glb" if args.model.suffix.lower() == ".glb" else "model.gltf"
    print(f"serving {args.model} at http://localhost:{server.server_port}/?model={name}", flush=True)
    server.serve_forever()


if __name__ == "__main__":
    main()
