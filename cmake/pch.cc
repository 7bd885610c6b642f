// The source of hsm_pch, the target that builds the precompiled header the others reuse.
