hull: &h {lpp_m: 5.5, beam_m: 0.8}
propeller: *h
