# The co-simulation master: a graph of FMU, native and hardware-link components (docs/master.md)
defaults:
  - /graph@_global_.graph: paper
  - _self_

name: master
# gauss_seidel: each instant resolved in dependency order (downstream blocks see fresh outputs);
# jacobi: every input reads one snapshot of the outputs (feedthrough paths lag one step)
ordering: gauss_seidel
# the compiled core runs graphs whose blocks all have C entry points (FMUs, native blocks, a hardware
# link with link.loop=c: the paced run in one C call, docs/hardware-link.md); false: the Python loop
compiled: true
# communication steps per call of the compiled core
chunk: 512
# a graph with a hardware link: records the paced run buffers until the logger takes them (16 s at 1 kHz);
# a record that finds the buffer full is dropped and counted, and the run ends degraded
ring: 16384
