#!/usr/bin/env bash
# Fetches the real-world test meshes into assets/meshes/ (git-ignored). Idempotent: does
# nothing when every file is already there. Installs nothing: the Debian packages are only
# downloaded (apt-get download) into a temporary folder and unpacked there.
#
#   libcgal-demo (CGAL's demo data, usr/share/doc/libcgal-dev/data.tar.gz, data/meshes/):
#     bunny00.off          closed Stanford bunny, 37,706 vertices, 75,408 triangles (genus 0)
#     elephant.off         closed elephant, 2,775 vertices, 5,558 triangles
#     mesh_with_border.off open surface with a boundary, 548 vertices, 1,014 triangles
#     cube_quad.off        cube as 6 quads
#     mesh_with_colors.off COFF with comments before the header, per-vertex colours,
#                          a pentagon and face colours
#   assimp-testmodels (usr/share/assimp/models/OBJ/):
#     box.obj              cube as 6 quads, with o/usemtl statements
#     spider.obj           1,368 faces in i/j/k form, with g/usemtl/vt/vn statements
#
#   npm's `bunny` package 1.0.1 (the registry's tarball; index.js exports {positions, cells}):
#     bunny_npm.off        the small Stanford bunny, 1,839 vertices, 3,674 triangles (open),
#                          converted to OFF here; the benchmark's fill-bound mesh (issue #5)
#
# Usage: scripts/fetch_assets.sh   (needs apt-get and network access to the Debian archive,
#                                   and npm, curl or wget with access to registry.npmjs.org)
set -euo pipefail
cd "$(dirname "$0")/.."
dest=assets/meshes
cgal_files=(bunny00.off elephant.off mesh_with_border.off cube_quad.off mesh_with_colors.off)
assimp_files=(box.obj spider.obj)

# npm's bunny: fetched and converted on its own, so the Debian meshes' early exit below
# does not skip it.
npm_bunny=bunny_npm.off
npm_version=1.0.1
if [ ! -s "$dest/$npm_bunny" ]; then
  mkdir -p "$dest"
  ntmp=$(mktemp -d)
  trap 'rm -rf "$ntmp"' EXIT
  tgz="$ntmp/bunny-$npm_version.tgz"
  url="https://registry.npmjs.org/bunny/-/bunny-$npm_version.tgz"
  if command -v npm > /dev/null; then
    (cd "$ntmp" && npm pack --silent "bunny@$npm_version" > /dev/null)
  elif command -v curl > /dev/null; then
    curl -fsSL -o "$tgz" "$url"
  else
    wget -q -O "$tgz" "$url"
  fi
  tar -xzf "$tgz" -C "$ntmp" package/index.js
  # index.js is `exports.positions=[[x,y,z],...];exports.cells=[[i,j,k],...]`: one array
  # per line after the split, one vertex or triangle per "],[".
  tr -d ' \n\r' < "$ntmp/package/index.js" |
    sed 's/;*exports\.cells=/\n/; s/^exports\.positions=//; s/;*$//' |
    awk 'NR == 1 { gsub(/^\[\[|\]\]$/, ""); nv = split($0, v, /\],\[/) }
         NR == 2 { gsub(/^\[\[|\]\]$/, ""); nf = split($0, f, /\],\[/) }
         END {
           print "OFF"; print nv, nf, 0
           for (i = 1; i <= nv; i++) { gsub(/,/, " ", v[i]); print v[i] }
           for (i = 1; i <= nf; i++) { gsub(/,/, " ", f[i]); print 3, f[i] }
         }' > "$dest/$npm_bunny.part"
  read -r nnv nnf _ < <(sed -n 2p "$dest/$npm_bunny.part")
  ntris=$(awk 'NR > 2 && NF == 4 && $1 == 3 { n++ } END { print n + 0 }' "$dest/$npm_bunny.part")
  if [ "$nnv" != 1839 ] || [ "$nnf" != 3674 ] || [ "$ntris" != 3674 ]; then
    echo "fetch_assets: unexpected npm bunny (nv=$nnv nf=$nnf triangles=$ntris)" >&2
    rm -f "$dest/$npm_bunny.part"
    exit 1
  fi
  mv "$dest/$npm_bunny.part" "$dest/$npm_bunny"
  rm -rf "$ntmp"
  trap - EXIT
  echo "fetch_assets: $dest/$npm_bunny (npm bunny $npm_version: $nnf triangles)"
fi

missing=0
for f in "${cgal_files[@]}" "${assimp_files[@]}"; do
  [ -s "$dest/$f" ] || missing=1
done
if [ $missing -eq 0 ]; then
  echo "fetch_assets: all meshes present in $dest"
  exit 0
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$dest"

# apt-get download runs as the _apt user where it can; a folder it may write to avoids the
# "unsandboxed" warning.
chmod 777 "$tmp"
download() {
  (cd "$tmp" && apt-get download -qq "$@") || {
    echo "fetch_assets: download failed, updating the package lists and retrying"
    apt-get update -qq
    (cd "$tmp" && apt-get download -qq "$@")
  }
}
download libcgal-demo assimp-testmodels

# CGAL: the meshes are inside a tarball inside the package.
dpkg-deb -x "$tmp"/libcgal-demo_*.deb "$tmp/cgal"
data_tar=$(find "$tmp/cgal" -name data.tar.gz | head -n 1)
[ -n "$data_tar" ] || { echo "fetch_assets: data.tar.gz not found in libcgal-demo" >&2; exit 1; }
members=()
for f in "${cgal_files[@]}"; do members+=("data/meshes/$f"); done
tar -xzf "$data_tar" -C "$tmp" "${members[@]}"
# Copy then rename, so that an interrupted run never leaves a partial file behind.
for f in "${cgal_files[@]}"; do cp "$tmp/data/meshes/$f" "$dest/$f.part" && mv "$dest/$f.part" "$dest/$f"; done

# assimp test models: plain files.
dpkg-deb -x "$tmp"/assimp-testmodels_*.deb "$tmp/assimp"
for f in "${assimp_files[@]}"; do
  src=$(find "$tmp/assimp" -path "*/models/OBJ/$f" | head -n 1)
  [ -n "$src" ] || { echo "fetch_assets: $f not found in assimp-testmodels" >&2; exit 1; }
  cp "$src" "$dest/$f.part" && mv "$dest/$f.part" "$dest/$f"
done

# Verify the bunny: header "OFF" then "37706 75408 0", and every face a triangle.
read -r nv nf _ < <(sed -n 2p "$dest/bunny00.off")
tris=$(awk 'NR > 2 && NF == 4 && $1 == 3 { n++ } END { print n + 0 }' "$dest/bunny00.off")
if [ "$nv" != 37706 ] || [ "$nf" != 75408 ] || [ "$tris" != 75408 ]; then
  echo "fetch_assets: unexpected bunny00.off (nv=$nv nf=$nf triangles=$tris)" >&2
  rm -f "$dest/bunny00.off"
  exit 1
fi
echo "fetch_assets: $dest: ${cgal_files[*]} ${assimp_files[*]} (bunny: $nf triangles)"
