//! Moving AI benchmark formats: `.map`, `.scen` (version 1) and the GPPC dynamic `version 2`
//! scenario with its `.patch` file.
