ipopt: {? [a]: 1}
