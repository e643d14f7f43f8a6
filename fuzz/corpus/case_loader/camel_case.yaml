hull: {lppM: 5.5, scaleRatio: 63.65}
