model: {kind: blade}
operation: {surge: free}
