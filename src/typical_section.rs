//! The 2-D plunge–pitch typical section (to be written).
