<?xml version="1.0"?>
<!-- The push-recovery hierarchy (hrp2_walking_push_recovery.xml) with the estimated external force fed to
     the preview and to the step-timing test (docs/balance.md, "A push that lasts"): a push still acting
     is seen in the measured CoM velocity against the commanded c̈₀, and the preview expects it to decay
     over external_force_decay. The sweep's variant `force` (configs/sweeps/external_force.xml). -->
<stride version="1">
  <include file="hrp2_walking_push_recovery.xml"/>
  <override name="preview" external_force="estimated" external_force_filter="0.01"
            external_force_threshold="0.2" external_force_decay="0.1"/>
</stride>
