# QoS of the UML vcan rig (see door_hal_ecu.yaml here): as ../qos_profiles.yaml, with the control
# deadline and liveliness lease widened for a guest whose one slow CPU delays a sample by tens
# of milliseconds now and then.
profiles:
  control:
    reliability: best_effort
    durability: volatile
    depth: 1
    deadline_ms: 100
    liveliness_lease_ms: 2000
  command:
    reliability: reliable
    durability: volatile
    depth: 16
  state:
    reliability: reliable
    durability: transient_local
    depth: 1
  diagnostics:
    reliability: reliable
    durability: transient_local
    depth: 4
