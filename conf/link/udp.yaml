# The UDP hardware link, protocol version 2 (docs/hardware-link.md). vafts-sim connects to the device
# here, vafts-device listens here. Loopback by default: set address to the device's IP to leave the host.
protocol: udp
address: 127.0.0.1
port: 47501
# a run ends with status link_lost when no valid state arrives for this long [s] (100 servo periods at 1 kHz)
timeout: 0.1
# at start, how long to wait for the device's first state [s]
connect_timeout: 5.0
# SCHED_FIFO priority of the master's loop while the link is open, so other processes cannot take its core
# for a time slice (needs root or CAP_SYS_NICE, else a warning); 0: leave the scheduler alone
priority: 10
# CPUs the master's loop is pinned to while the link is open, e.g. [0]; null: leave the affinity alone
cpus: null
# the loop sleeps to an absolute deadline this long [s] before each slot, then busy-waits to it
spin: 5.0e-5
# keep the loop's CPUs (cpus, or all it may use) from halting while it sleeps between deadlines: a spinner at
# SCHED_IDLE per CPU (any other thread preempts it) and /dev/cpu_dma_latency held at 0. Waking a halted CPU, above
# all a virtual one, costs up to milliseconds; the price is those CPUs' idle time (docs/hardware-link.md)
keep_awake: true
# the paced exchange of each step: c (compiled, vafts_cosim/hil/c/rtlink.c) or python (the baseline loop)
loop: c
# a run whose fraction of missed steps (no answer before the slot ended, or started a period late) exceeds
# this ends with status degraded (exit code 3) instead of ok: 0.1 %
max_miss_fraction: 1.0e-3
