# The paper graph with the plant replaced by a device behind the UDP link (docs/hardware-link.md):
# a real device's bridge or vafts-device at link.address:link.port. The link paces the run to wall-clock
# time; its round trip, deadline misses and the device's status are logged on /link.
defaults:
  - paper
  - _self_

name: hil
components:
  plant:
    kind: hardware
    path: null
    # the root `link` group (conf/link), which vafts-device reads too
    link:
      protocol: ${link.protocol}
      address: ${link.address}
      port: ${link.port}
      timeout: ${link.timeout}
      connect_timeout: ${link.connect_timeout}
      priority: ${link.priority}
      cpus: ${link.cpus}
      spin: ${link.spin}
      keep_awake: ${link.keep_awake}
      loop: ${link.loop}
      max_miss_fraction: ${link.max_miss_fraction}
