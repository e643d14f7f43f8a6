propeller: {blade_count: 99999999999999999999}
