# Sourced by the tests that compare whole runs. output_digest DIR prints a hash of every output
# file of a run, metrics.json without its wall-clock "timing" block: two runs that should be
# byte-identical print the same lines.
output_digest() {
  (cd "$1" && find . -type f ! -name metrics.json | sort | xargs sha256sum
   python3 -c 'import json; d=json.load(open("metrics.json")); d.pop("timing"); print(json.dumps(d))' |
     sha256sum)
}
