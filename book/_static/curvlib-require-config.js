// Resolve RequireJS modules (the ipywidgets manager and the fonts it loads)
// against the book's _static/ folder, wherever the page lives, instead of
// against the page's own folder.
(function () {
  "use strict";
  var src = document.currentScript && document.currentScript.src;
  if (src && window.require && window.require.config) {
    window.require.config({baseUrl: src.replace(/[^/]*$/, "")});
  }
})();
