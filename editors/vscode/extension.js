// Starts `cslc lsp` for .csl files (and CSL .xml files) and connects VS Code's client to it.
const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

let client;

function activate(context) {
  const config = vscode.workspace.getConfiguration('csl');
  const command = config.get('cslcPath') || 'cslc';
  const serverOptions = {
    run: { command, args: ['lsp'], transport: TransportKind.stdio },
    debug: { command, args: ['lsp'], transport: TransportKind.stdio },
  };
  const documentSelector = [{ scheme: 'file', language: 'csl' }];
  if (config.get('xml')) documentSelector.push({ scheme: 'file', language: 'xml' });
  const clientOptions = {
    documentSelector,
    initializationOptions: config.get('controller') ? { controller: config.get('controller') } : {},
  };
  client = new LanguageClient('csl', 'CSL language server', serverOptions, clientOptions);
  context.subscriptions.push({ dispose: () => client && client.stop() });
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
