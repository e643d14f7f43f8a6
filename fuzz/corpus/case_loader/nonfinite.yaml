hull: {lpp_m: .inf, beam_m: .nan}
