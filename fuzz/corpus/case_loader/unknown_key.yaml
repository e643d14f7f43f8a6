nmae: x
hull: {lpp_m: 1}
